#include "render/gpu_batch_timing.h"

#include <algorithm>
#include <limits>

#include "core/accel/structure_kinds.h"

namespace accelscope {

std::optional<Traversal> gpu_kernel_for(Traversal t) {
    if (GpuTracer::has_kernel(t)) return t;
    for (Traversal k : GpuTracer::traversals())
        if (structure_of(k) == structure_of(t)) return k;
    return std::nullopt;
}

std::string time_gpu_batch(GpuTracer& tracer, const Scene& scene, const Accel& accel, Traversal t,
                           std::span<const Ray> rays, bool any_hit, uint32_t repeat,
                           GpuBatchTime& out, GpuTraceRequest request) {
    out = GpuBatchTime{};
    const std::optional<Traversal> kernel = gpu_kernel_for(t);
    if (!kernel)
        return std::string("no GPU kernel for ") + structure_name(structure_of(t)) +
               " (GPU kernels: " + GpuTracer::kernel_names() + ")";
    if (std::string err = tracer.upload(scene, accel); !err.empty()) return err;
    request.traversal = *kernel;
    request.any_hit = any_hit;
    double best = std::numeric_limits<double>::infinity();
    GpuTraceResult r;
    for (uint32_t i = 0; i <= std::max(repeat, 1u); ++i) {  // i = 0 warms up
        if (std::string err = tracer.trace(rays, request, r); !err.empty()) return err;
        if (i > 0) best = std::min(best, r.gpu_seconds());
    }
    out.seconds = best;
    out.hits =
        size_t(std::count_if(r.hits.begin(), r.hits.end(), [](const Hit& h) { return h.valid(); }));
    return {};
}

}  // namespace accelscope
