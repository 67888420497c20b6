#pragma once
// Timing a ray batch on the GPU tracer (render/gpu_tracer.h) for the cost lab (issue 17): the
// structure uploaded, the batch traced once to warm up and then `repeat` times, the best GPU
// time kept. `accelscope sweep --device gpu` and the Cost lab's "time on the GPU" use it.
#include <optional>
#include <span>
#include <string>

#include "render/gpu_tracer.h"

namespace accelscope {

// The kernel that traces `t`'s kind on the GPU: `t` when it has one, else the kind's kernel (the
// wide BVHs' simd, packet and stream traversals visit in the order of their "scalar" kernel);
// nullopt when the kind has none.
std::optional<Traversal> gpu_kernel_for(Traversal t);

struct GpuBatchTime {
    double seconds = 0.0;  // one trace of the batch, the best of `repeat`
    size_t hits = 0;       // rays that hit (any hit: were blocked)
};

// Needs the tracer's context current. An error (upload or trace) names the problem.
std::string time_gpu_batch(GpuTracer& tracer, const Scene& scene, const Accel& accel, Traversal t,
                           std::span<const Ray> rays, bool any_hit, uint32_t repeat,
                           GpuBatchTime& out, GpuTraceRequest request = {});

}  // namespace accelscope
