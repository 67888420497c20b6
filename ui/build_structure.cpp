#include "ui/build_structure.h"

#include <chrono>

namespace accelscope {

BuiltStructure build_structure(const Scene& scene, const AccelBuildParams& params,
                               const JobControl& job) {
    const auto t0 = std::chrono::steady_clock::now();
    BuiltStructure s;
    s.kind = params.kind;
    s.params = params.bvh;
    s.kd_params = params.kd;
    s.grid_params = params.grid;
    Accel a = build_accel(scene, params, job);
    const bool stopped = job.stop.stop_requested();
    if (!stopped) s.summary = compute_accel_stats(a, params.cost());
    switch (params.kind) {
        case StructureKind::Bvh:
            // build_accel shares the tree; the list keeps its own copy (the replay edits BVHs).
            if (!stopped) s.bvh = *a.bvh;
            if (s.summary.bvh) s.stats = *s.summary.bvh;
            break;
        case StructureKind::Kdtree:
            if (!stopped) s.kd = std::move(a.kd);
            break;
        case StructureKind::Grid:
            if (!stopped) s.grid = std::move(a.grid);
            break;
    }
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
}

}  // namespace accelscope
