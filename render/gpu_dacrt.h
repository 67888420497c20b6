#pragma once
// Divide-and-conquer ray tracing (Mora 2011) on the GPU through VBHH13's task pool (issue 18;
// render/shaders/gpu_dacrt.glsl; docs/algorithms.md section 10): the rays and the triangles are
// partitioned together, cell by cell, with no structure stored. The GPU tracer (gpu_tracer.h)
// runs it for requests with GpuMethod::Dacrt, over the rays, triangles and hit buffers it owns;
// hits equal the CPU tracers' (the same triangle test and tie rule). Needs a current context.
#include <cstdint>
#include <memory>
#include <string>

#include "core/bvh/build/gpu_pool_log.h"
#include "core/geometry/aabb.h"

namespace accelscope {

struct GpuDacrtReport {
    double gpu_seconds = 0.0;  // the passes of every batch, to each one's last counter read
    uint32_t batches = 0;      // pool runs (rays in batches, so the id buffers stay bounded)
    uint32_t batch_rays = 0;   // rays per batch at the end (halved when the ids did not fit)
    uint32_t rounds = 0, dispatches = 0;
    uint32_t grows = 0;                      // times a buffer was too small and a batch was redone
    uint32_t tasks = 0;                      // task records pushed, over all batches
    uint64_t box_tests = 0, prim_tests = 0;  // ray-cell and ray-triangle tests, all rays
    uint64_t id_slots = 0;                   // the most ray and triangle id slots one batch used
    GpuPoolLog pool;                         // the last batch's task records
};

class GpuDacrt {
  public:
    static std::unique_ptr<GpuDacrt> create(std::string& error);
    ~GpuDacrt();
    GpuDacrt(const GpuDacrt&) = delete;
    GpuDacrt& operator=(const GpuDacrt&) = delete;

    // Closest hits of rays [0, rays) bound at 0 (trace_common.glsl's GpuRay) against `tris`
    // triangles bound at 1 inside `bounds`, into the hits bound at 5; with `counts`, each ray's
    // cell and triangle tests into the uvec2 counts buffer `counts` (0: none). `batch` and
    // `records` (tests): the rays per pool run and the task records to start with (0: defaults);
    // a full buffer grows, too many ids halve the batch, and the batch is redone.
    std::string trace(uint32_t rays, uint32_t tris, const Aabb& bounds, unsigned counts,
                      GpuDacrtReport& report, uint32_t batch = 0, uint32_t records = 0);

  private:
    GpuDacrt() = default;
    struct Passes;
    std::unique_ptr<Passes> passes_;
};

}  // namespace accelscope
