#pragma once
// One entry point for every BVH builder: the CLI, the GUI, benchmarks and tests all call this.
#include <vector>

#include "core/bvh/build/build_params.h"
#include "core/bvh/bvh.h"
#include "core/bvh/insertion/build_incremental.h"
#include "core/bvh/insertion/optimize_insertion.h"
#include "core/job.h"
#include "core/scene/scene.h"

namespace accelscope {

// What the insertion builders report beyond the tree (empty for the top-down builders).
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
};

// Builds the BVH of params.builder over the scene's triangles. Returns an empty Bvh when the
// scene is empty or the job was stopped. params must be valid (see validate()). `log` (optional)
// receives the per-pass log of insertion-opt and incremental.
Bvh build_bvh(const Scene& scene, const BvhBuildParams& params, const JobControl& job = {},
              BvhBuildLog* log = nullptr);
Bvh build_bvh(const BuildPrims& prims, const BvhBuildParams& params, const JobControl& job = {},
              BvhBuildLog* log = nullptr);

// BHH13 on a built tree: converts to one primitive per leaf, optimises, compacts.
Bvh optimize_insertion(const Bvh& initial, const BuildPrims& prims, const BvhBuildParams& params,
                       const JobControl& job = {}, BvhBuildLog* log = nullptr);

}  // namespace accelscope
