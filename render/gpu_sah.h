#pragma once
// VBHH13's GPU binned-SAH build through a task pool (issue 18; Vinkler et al. 2013;
// docs/algorithms.md section 10): render/shaders/gpu_sah.glsl over task_pool.glsl (the pool
// shared with DACRT, render/gpu_task_pool.h). Persistent workgroups take
// tasks (a node in a phase) and work chunks from a queue with atomic head, tail and active
// counters; large nodes are binned and partitioned by many workgroups at once, small ones by one
// workgroup in one step, and phases of different nodes overlap. The CPU only re-dispatches the
// workers until the counters say the build is done (no workgroup ever waits for another to start,
// so the pool cannot hang on llvmpipe or a GPU). Needs a current GL 4.3+ context.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/bvh/build/build_prims.h"
#include "core/bvh/build/gpu_bvh_backend.h"
#include "core/bvh/build/gpu_pool_log.h"
#include "core/bvh/build/top_down_config.h"
#include "core/bvh/bvh.h"
#include "render/gpu_lbvh.h"

namespace accelscope {

using GpuPoolReport = GpuPoolLog;  // core/bvh/build/gpu_pool_log.h

class GpuSah {
  public:
    static std::unique_ptr<GpuSah> create(std::string& error);
    ~GpuSah();
    GpuSah(const GpuSah&) = delete;
    GpuSah& operator=(const GpuSah&) = delete;

    static constexpr uint32_t kMaxBins = kGpuSahMaxBins;  // MAX_BINS of the shader

    // config.bins must be 2..kMaxBins. `capacity` (tests): the task records to start with
    // (0: enough for any tree); a full buffer grows and the build is redone.
    std::string build(const BuildPrims& prims, const BinnedSahConfig& config, Bvh& out,
                      GpuBuildReport* report = nullptr, GpuPoolReport* pool = nullptr,
                      uint32_t capacity = 0);

  private:
    GpuSah() = default;
    struct Passes;
    std::unique_ptr<Passes> passes_;
};

}  // namespace accelscope
