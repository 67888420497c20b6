#include "app/explorer/build_structure.h"

#include <chrono>

#include "render/gpu_bvh_builders.h"

namespace accelscope {

BuiltStructure build_structure(const Scene& scene, const AccelBuildParams& params,
                               const JobControl& job) {
    const auto t0 = std::chrono::steady_clock::now();
    BuiltStructure s;
    s.params = params;
    Accel a = build_accel(scene, params, job);
    s.gpu_pool = take_gpu_pool_log();  // a gpu-sah build's task pool, asked from this thread
    if (!job.stop.stop_requested()) {
        s.summary = compute_accel_stats(a, cost_of(params));
        s.accel = std::move(a);
    }
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
}

}  // namespace accelscope
