#pragma once
// What the sequential and the parallel BHH13 optimisers share (docs/algorithms.md section 5): the
// pass logs, the batch selection (step 1), one node's removal and re-insertion (steps 2-4) and the
// termination rule over the passes so far.
#include <algorithm>
#include <random>
#include <vector>

#include "core/bvh/insertion/dynamic_bvh.h"
#include "core/bvh/insertion/insertion_params.h"
#include "core/bvh/insertion/insertion_search.h"
#include "core/job.h"

namespace accelscope {

struct InsertionPassLog {
    uint32_t pass = 0;
    double cost_before = 0.0, cost_after = 0.0;  // C(T) of the one-primitive-per-leaf tree
    uint32_t nodes_updated = 0;
    double seconds = 0.0;
};

struct InsertionOptLog {
    double initial_cost = 0.0, final_cost = 0.0;
    std::vector<InsertionPassLog> passes;
    bool reverted = false;  // the last pass ended above the initial cost: initial tree restored
    double seconds = 0.0;
};

// The batch of one pass (step 1): inner nodes other than the root, by decreasing measure (ties:
// lower id first), or a uniform random sample for InsertionMeasure::Random.
// `skip` (optional, indexed by node): nodes with a non-zero entry are not selected.
// `area_scratch` (optional): storage for every node's area, kept by a caller that selects once
// per pass (the pages of a 2N-float array are then touched once).
std::vector<uint32_t> select_insertion_batch(const DynamicBvh& t, const InsertionOptParams& p,
                                             std::mt19937_64& rng,
                                             const std::vector<uint8_t>* skip = nullptr,
                                             std::vector<float>* area_scratch = nullptr);

// Steps 2-4 for one node: removes n and re-inserts its children. n must be an inner node other
// than the root. Returns the freed nodes (now the parents of the two re-inserted children).
template <class Observer>
DynRemoval reinsert_node(DynamicBvh& t, uint32_t n, InsertionSearchScratch& scratch,
                         Observer& obs) {
    const DynRemoval r = t.remove(n, obs);
    for (int k = 0; k < 2; ++k) {
        const uint32_t x = r.detached[k];
        const InsertionCandidate best = find_best_sibling(t, t.nodes[x].box, scratch, obs);
        t.insert(x, best.sibling, r.freed[k], obs);
    }
    return r;
}

namespace detail {

// The passes so far, for the termination rule; shared by the sequential and parallel optimisers.
struct PassHistory {
    std::vector<double> costs;          // costs[k]: after pass k (index 0: the start)
    std::vector<double> selected{0.0};  // nodes selected in all after pass k
    double inner_nodes = 1.0;

    PassHistory(double initial_cost, double inner) : costs{initial_cost}, inner_nodes(inner) {}

    // Logs the finished pass pl (cost_after set) of a batch of `batch` nodes and reports the
    // progress; true when the termination rule stops the optimisation: min_improvement per sweep
    // over the last `window` passes, scaled to the window's share of the inner nodes (see
    // InsertionOptParams::min_improvement).
    bool end_pass(const InsertionOptParams& p, const InsertionPassLog& pl, size_t batch,
                  InsertionOptLog& log, const JobControl& job) {
        log.passes.push_back(pl);
        costs.push_back(pl.cost_after);
        selected.push_back(selected.back() + double(batch));
        job.report(double(pl.pass + 1) / p.max_passes);
        if (costs.size() <= p.window) return false;
        const size_t w = costs.size() - 1 - p.window;
        const double ref = costs[w];
        const double sweeps =
            p.per_sweep ? std::min(1.0, (selected.back() - selected[w]) / inner_nodes) : 1.0;
        return ref - costs.back() <= p.min_improvement * sweeps * ref;
    }
};

// The end of an optimisation: the final cost, and plain BHH13 (no reject_worse) ending above its
// start restores the initial tree.
inline void end_optimisation(DynamicBvh& t, DynamicBvh& initial, const InsertionOptParams& p,
                             const PassHistory& h, InsertionOptLog& log) {
    log.final_cost = h.costs.back();
    if (!p.reject_worse && log.final_cost > log.initial_cost) {
        t = std::move(initial);
        log.final_cost = log.initial_cost;
        log.reverted = true;
    }
}

// Change of the inner-node area sum made by the trial recorded in `log` (first saved state of
// each node against its current state).
inline double trial_area_delta(const DynamicBvh& t, const DynamicBvh::UndoLog& log,
                               std::vector<uint32_t>& seen, uint32_t stamp) {
    double d = 0.0;
    for (const auto& [id, old] : log.saved) {
        if (seen[id] == stamp) continue;
        seen[id] = stamp;
        const DynNode& now = t.nodes[id];
        if (!now.is_leaf()) d += now.box.area();
        if (!old.is_leaf()) d -= old.box.area();
    }
    return d;
}

}  // namespace detail

}  // namespace accelscope
