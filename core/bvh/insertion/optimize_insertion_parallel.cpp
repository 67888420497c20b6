#include "core/bvh/insertion/optimize_insertion_parallel.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <random>

#include "core/bvh/insertion/commit_marking.h"
#include "core/bvh/insertion/insertion_search.h"

namespace accelscope {

namespace {

// Whether n hangs below the root (not inside a subtree detached earlier in the round).
bool attached(const DynamicBvh& t, uint32_t n) {
    while (t.nodes[n].parent != kInvalidId) n = t.nodes[n].parent;
    return n == t.root;
}

struct RoundUpdate {
    uint32_t node;
    DynRemoval removal;
    InsertionCandidate best[2];
};

}  // namespace

InsertionOptLog optimize_insertion_parallel(DynamicBvh& t, const InsertionOptParams& p,
                                            const SahCost& c, const JobControl& job) {
    using clock = std::chrono::steady_clock;
    const auto t_start = clock::now();
    const auto since = [](clock::time_point a) {
        return std::chrono::duration<double>(clock::now() - a).count();
    };
    InsertionOptLog log;
    log.initial_cost = log.final_cost = t.cost(c);
    if (t.nodes.size() < 5 || p.max_passes == 0) {
        log.seconds = since(t_start);
        return log;
    }
    const uint32_t round_size = std::max<uint32_t>(1, p.parallel_round);
    std::mt19937_64 rng(p.seed);
    NullObserver quiet;
    InsertionSearchScratch scratch;
    tbb::enumerable_thread_specific<InsertionSearchScratch> scratches;
    std::vector<uint32_t> stamp(t.nodes.size(), 0), seen(t.nodes.size(), 0),
        mark(t.nodes.size(), 0);
    std::vector<uint8_t> rejected(t.nodes.size(), 0);
    std::vector<float> areas;  // select_insertion_batch's scratch
    uint32_t trial_id = 0, mark_id = 0;
    DynamicBvh::UndoLog undo;
    detail::PassHistory history(log.initial_cost, double(t.nodes.size() / 2));
    DynamicBvh initial;
    if (!p.reject_worse) initial = t;
    // With reject_worse: whether the trial since begin_trial lowered the inner-node area sum
    // (ends the trial when it did); and what a kept update leaves behind.
    const auto lowers_cost = [&] {
        if (++trial_id == 0) {
            std::fill(seen.begin(), seen.end(), 0u);
            trial_id = 1;
        }
        if (detail::trial_area_delta(t, undo, seen, trial_id) >= 0.0) return false;
        t.end_trial();
        for (const auto& saved : undo.saved) rejected[saved.first] = 0;  // changed
        return true;
    };
    InsertionPassLog pl;
    const auto keep = [&](const DynRemoval& r) {
        stamp[r.freed[0]] = stamp[r.freed[1]] = pl.pass + 1;
        ++pl.nodes_updated;
    };
    std::vector<RoundUpdate> round;
    std::vector<uint32_t> deferred;
    for (uint32_t pass = 0; pass < p.max_passes; ++pass) {
        if (job.stopped()) break;
        if (p.time_budget_seconds > 0.0 && since(t_start) >= p.time_budget_seconds) break;
        const auto t_pass = clock::now();
        pl = InsertionPassLog{};
        pl.pass = pass;
        pl.cost_before = history.costs.back();
        std::vector<uint32_t> queue =
            select_insertion_batch(t, p, rng, p.reject_worse ? &rejected : nullptr, &areas);
        const size_t batch_size = queue.size();
        for (size_t i = 0; i < queue.size() && !job.stopped();) {
            // 1. Independent removals (marked with removal_id).
            const uint32_t removal_id = ++mark_id, commit_id = ++mark_id;
            round.clear();
            if (p.reject_worse) t.begin_trial(undo);
            while (i < queue.size() && round.size() < round_size) {
                const uint32_t n = queue[i++];
                if (n == t.root || stamp[n] == pass + 1 || t.nodes[n].is_leaf()) continue;
                // A node inside (or the root of) a subtree the round detached waits, as one
                // whose neighbourhood a removal of the round touched.
                bool free = attached(t, n);
                const DynNode& d = t.nodes[n];
                const uint32_t par = d.parent, sib = free ? t.sibling(n) : kInvalidId;
                const uint32_t g = free ? t.nodes[par].parent : kInvalidId;
                const uint32_t near[6] = {n, par, sib, d.child[0], d.child[1], g};
                for (uint32_t x : near) free = free && (x == kInvalidId || mark[x] != removal_id);
                if (!free) {
                    deferred.push_back(n);  // a later round
                    continue;
                }
                for (uint32_t x : near)
                    if (x != kInvalidId) mark[x] = removal_id;
                round.push_back({n, t.remove(n, quiet), {}});
            }
            queue.insert(queue.end(), deferred.begin(), deferred.end());
            deferred.clear();
            if (round.empty()) {
                t.end_trial();
                continue;
            }
            // 2. All re-insertion positions, concurrently, on the tree without the round's
            // subtrees.
            tbb::parallel_for(size_t(0), 2 * round.size(), [&](size_t k) {
                RoundUpdate& u = round[k / 2];
                const uint32_t x = u.removal.detached[k % 2];
                u.best[k % 2] = find_best_sibling(t, t.nodes[x].box, scratches.local());
            });
            // 3. Commits in order; a stale result is searched again.
            CommitMarking<NullObserver> m;
            m.inner = &quiet;
            m.mark = &mark;
            m.round = commit_id;
            for (const RoundUpdate& u : round)
                for (int k = 0; k < 2; ++k) {
                    const uint32_t x = u.removal.detached[k];
                    InsertionCandidate best = u.best[k];
                    if (mark[best.sibling] == commit_id)
                        best = find_best_sibling(t, t.nodes[x].box, scratch);
                    t.insert(x, best.sibling, u.removal.freed[k], m);
                }
            if (p.reject_worse && !lowers_cost()) {
                // The round as a whole did not lower the cost: roll it back and take its updates
                // one by one as the sequential optimiser does, each kept only when it lowers it.
                t.undo(undo);
                for (const RoundUpdate& u : round) {
                    const uint32_t n = u.node;
                    if (n == t.root || stamp[n] == pass + 1 || t.nodes[n].is_leaf()) continue;
                    t.begin_trial(undo);
                    const DynRemoval r = reinsert_node(t, n, scratch, quiet);
                    if (!lowers_cost()) {
                        t.undo(undo);
                        stamp[n] = pass + 1;
                        rejected[n] = 1;
                        continue;
                    }
                    keep(r);
                }
                continue;
            }
            for (const RoundUpdate& u : round) keep(u.removal);
        }
        pl.cost_after = t.cost(c);
        pl.seconds = since(t_pass);
        if (history.end_pass(p, pl, batch_size, log, job)) break;
    }
    detail::end_optimisation(t, initial, p, history, log);
    log.seconds = since(t_start);
    return log;
}

}  // namespace accelscope
