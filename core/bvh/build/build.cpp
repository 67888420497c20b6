#include "core/bvh/build/build.h"

#include <chrono>

#include "core/bvh/insertion/dynamic_bvh.h"
#include "core/bvh/insertion/optimize_insertion.h"

namespace accelscope {

Bvh optimize_insertion(const Bvh& initial, const BuildPrims& prims,
                       const InsertionOptConfig& config, const JobControl& job, BvhBuildLog* log) {
    if (initial.empty()) return {};
    const auto t0 = std::chrono::steady_clock::now();
    DynamicBvh t = DynamicBvh::from_bvh(initial, prims);
    const InsertionOptLog l = optimize_insertion(t, config.passes, config.cost, job);
    if (job.stopped()) return {};
    Bvh out = t.to_bvh(config.cost, config.max_leaf, config.max_depth);
    if (log) {
        log->initial_cost = l.initial_cost;
        log->passes = l.passes;
        log->reverted = l.reverted;
        log->optimise_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return out;
}

Bvh build_bvh(const BuildPrims& prims, const BvhBuildParams& params, const Executor& exec,
              const JobControl& job, BvhBuildLog* log) {
    if (log) *log = BvhBuildLog{};
    return builder_row(params.builder).build(prims, params, exec, job, log);
}

Bvh build_bvh(const BuildPrims& prims, const BvhBuildParams& params, const JobControl& job,
              BvhBuildLog* log) {
    return build_bvh(prims, params, Executor::of(params.parallel), job, log);
}

Bvh build_bvh(const Scene& scene, const BvhBuildParams& params, const JobControl& job,
              BvhBuildLog* log) {
    return build_bvh(make_build_prims(scene), params, job, log);
}

}  // namespace accelscope
