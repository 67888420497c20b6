#include "core/bvh/build/build.h"

#include <chrono>

#include "core/bvh/build/build_binned_sah.h"
#include "core/bvh/build/build_median.h"
#include "core/bvh/build/build_sweep_sah.h"

namespace accelscope {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Bvh build_top_down_kind(const BuildPrims& prims, BvhBuilder builder, const BvhBuildParams& params,
                        const JobControl& job, BvhBuildLog* log) {
    switch (builder) {
        case BvhBuilder::MedianSpatial:
            return build_median_spatial(prims, params, job);
        case BvhBuilder::MedianObject:
            return build_median_object(prims, params, job);
        case BvhBuilder::SweepSah:
            return build_sweep_sah(prims, params, job);
        case BvhBuilder::BinnedSah:
            return build_binned_sah(prims, params, job);
        case BvhBuilder::Incremental: {
            IncrementalLog il;
            Bvh bvh = build_incremental(prims, params.incremental, params.insertion, params.cost,
                                        params.max_leaf, params.max_depth, job, &il);
            if (log) {
                log->initial_seconds = il.insert_seconds;
                log->optimise_seconds = il.update_seconds;
                log->insertions = il.inserted;
                log->conflicts = il.conflicts;
                log->updates = il.updates;
                log->passes = il.passes;
            }
            return bvh;
        }
        case BvhBuilder::InsertionOpt:
            break;
    }
    return {};
}
}  // namespace

Bvh optimize_insertion(const Bvh& initial, const BuildPrims& prims, const BvhBuildParams& params,
                       const JobControl& job, BvhBuildLog* log) {
    if (initial.empty()) return {};
    const auto t0 = std::chrono::steady_clock::now();
    DynamicBvh t = DynamicBvh::from_bvh(initial, prims);
    const InsertionOptLog l = optimize_insertion(t, params.insertion, params.cost, job);
    if (job.stopped()) return {};
    Bvh out = t.to_bvh(params.cost, params.max_leaf, params.max_depth);
    if (log) {
        log->initial_cost = l.initial_cost;
        log->passes = l.passes;
        log->reverted = l.reverted;
        log->optimise_seconds = seconds_since(t0);
    }
    return out;
}

Bvh build_bvh(const BuildPrims& prims, const BvhBuildParams& params, const JobControl& job,
              BvhBuildLog* log) {
    if (log) *log = BvhBuildLog{};
    if (params.builder != BvhBuilder::InsertionOpt)
        return build_top_down_kind(prims, params.builder, params, job, log);
    // insertion-opt: the first half of the progress bar is the initial build.
    const auto t0 = std::chrono::steady_clock::now();
    const JobControl first{[&](double f) { job.report(0.3 * f); }, job.stop};
    BvhBuildLog initial_log;
    const Bvh initial =
        build_top_down_kind(prims, params.insertion_from, params, first, &initial_log);
    const double initial_seconds = seconds_since(t0);
    if (job.stopped()) return {};
    const JobControl second{[&](double f) { job.report(0.3 + 0.7 * f); }, job.stop};
    Bvh out = optimize_insertion(initial, prims, params, second, log);
    if (log) {
        log->initial_seconds = initial_seconds;
        if (params.insertion_from == BvhBuilder::Incremental) {
            // The incremental build's own update passes come first.
            log->passes.insert(log->passes.begin(), initial_log.passes.begin(),
                               initial_log.passes.end());
            log->insertions = initial_log.insertions;
            log->updates = initial_log.updates;
        }
    }
    job.report(1.0);
    return out;
}

Bvh build_bvh(const Scene& scene, const BvhBuildParams& params, const JobControl& job,
              BvhBuildLog* log) {
    return build_bvh(make_build_prims(scene), params, job, log);
}

}  // namespace accelscope
