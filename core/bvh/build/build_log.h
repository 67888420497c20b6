#pragma once
// What the insertion builders report beyond the tree (BHH13 passes, BHH15 insertions and
// updates); empty for the top-down builders.
#include <cstdint>
#include <vector>

#include "core/bvh/insertion/insertion_passes.h"

namespace accelscope {

struct BvhBuildLog {
    // insertion-opt: the initial build; incremental: the searches and insertions.
    double initial_seconds = 0.0;
    double initial_cost = 0.0;      // insertion-opt: C(T) of the initial tree (before optimisation)
    double optimise_seconds = 0.0;  // all BHH13 passes (incremental: all global updates)
    uint64_t insertions = 0;        // incremental: primitives inserted
    uint64_t conflicts = 0;         // incremental, parallel: searches repeated after a conflict
    uint32_t updates = 0;           // incremental: global updates run
    bool reverted = false;          // insertion-opt: optimisation ended above the start; undone
    // Every BHH13 pass (cost of the one-primitive-per-leaf tree before compaction).
    std::vector<InsertionPassLog> passes;
    // A GPU builder (gpu_bvh_backend.h): its passes' time (GL timer queries, or the dispatches
    // to glFinish where the queries miss the work: llvmpipe), and the transfers around them.
    double gpu_seconds = 0.0, gpu_upload_seconds = 0.0, gpu_download_seconds = 0.0;
    uint32_t gpu_dispatches = 0;
    bool gpu_timer_used = false;
    uint32_t gpu_pool_rounds = 0, gpu_pool_tasks = 0;  // gpu-sah: worker dispatches, task records
};

}  // namespace accelscope
