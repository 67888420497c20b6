#include "core/bvh/replay/incremental_recording.h"

#include <chrono>
#include <span>

#include "core/bvh/insertion/build_incremental.h"
#include "core/observer/event_recorder.h"

namespace accelscope {

namespace {

// Forwards to the recorder, dropping the search events when they are not wanted.
struct RecordingFilter : NullObserver {
    static constexpr bool kEnabled = true;
    EventRecorder* rec;
    bool search;
    void node_removed(uint32_t n) { rec->node_removed(n); }
    void candidate_popped(uint32_t n, float induced) {
        if (search) rec->candidate_popped(n, induced);
    }
    void node_inserted(uint32_t f, uint32_t y) { rec->node_inserted(f, y); }
    void refit(uint32_t n) {
        if (search) rec->refit(n);
    }
    void tree_cost(float c) { rec->tree_cost(c); }
};

}  // namespace

InsertionRecording record_incremental_build(const BuildPrims& prims, const IncrementalParams& p,
                                            const InsertionOptParams& updates, const SahCost& c,
                                            bool search_events, const JobControl& job) {
    const auto t0 = std::chrono::steady_clock::now();
    InsertionRecording r;
    r.kind = RecordingKind::IncrementalBuild;
    r.cost = c;
    r.has_search_events = search_events;
    const size_t n = prims.boxes.size();
    if (n == 0) return r;
    IncrementalParams sequential = p;
    sequential.parallel = false;
    r.order = insertion_order(prims, p.order, p.seed);
    IncrementalBuilder builder(prims, sequential, updates, c);
    EventRecorder recorder;
    RecordingFilter filter;
    filter.rec = &recorder;
    filter.search = search_events;
    const JobControl quiet{{}, job.stop};
    for (size_t k = 0; k < n; ++k) {
        if (job.stopped()) return r;
        const uint32_t prim = r.order[k];
        // DynamicBvh::add_leaf appends: the leaf gets the next id (checked below).
        const auto leaf = uint32_t(builder.tree().nodes.size());
        recorder.leaf_added(leaf, prim);
        builder.insert(std::span<const uint32_t>(&prim, 1), filter, quiet);
        if (leaf >= builder.tree().nodes.size() || builder.tree().nodes[leaf].prim != prim)
            return r;
        if ((k & 4095) == 0) job.report(0.9 * double(k) / double(n));
    }
    builder.finish(filter, quiet);
    if (job.stopped()) return r;
    const DynamicBvh& built = builder.tree();
    // The replay's start: every leaf at its id, detached; inner nodes blank; no root.
    r.initial.nodes.resize(built.nodes.size());
    for (size_t i = 0; i < built.nodes.size(); ++i)
        if (built.nodes[i].prim != kInvalidId) {
            r.initial.nodes[i].box = built.nodes[i].box;
            r.initial.nodes[i].prim = built.nodes[i].prim;
        }
    r.events = std::move(recorder.events);
    r.log.passes = builder.log().passes;
    r.log.final_cost = built.cost(c);
    if (!r.log.passes.empty()) r.log.initial_cost = r.log.passes.front().cost_before;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    job.report(0.95);
    // The stream must rebuild the tree node for node (a reverted global update would not).
    InsertionReplayer replay(r, SIZE_MAX);
    if (!index_insertion_recording(r) || !replay.seek(r.events.size()) ||
        replay.tree().root != built.root || replay.tree().nodes != built.nodes) {
        r.events.clear();
        r.clear_index();
    }
    job.report(1.0);
    return r;
}

}  // namespace accelscope
