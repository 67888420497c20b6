#pragma once
// The host side of VBHH13's task pool (render/shaders/task_pool.glsl; docs/algorithms.md section
// 10): its counters, records and trace buffers, and the loop that re-dispatches the persistent
// workers until the counters say the work is done. The CPU manages nothing else: the workers pop
// tasks and push their children themselves. gpu-sah and DACRT use it. Needs a current context.
#include <cstdint>
#include <string>

#include "core/bvh/build/gpu_pool_log.h"

namespace accelscope {

class GpuTaskPool {
  public:
    GpuTaskPool();
    ~GpuTaskPool();
    GpuTaskPool(const GpuTaskPool&) = delete;
    GpuTaskPool& operator=(const GpuTaskPool&) = delete;

    // The shader defines the pool part needs: "#define WG 64\n#define POOL_BINDING 9\n".
    static std::string defines(uint32_t first_binding);
    // Persistent workgroups about as many as the GL runs at once: on llvmpipe a few (one per
    // thread), on a large GPU about a thousand groups of 64 (an H100: 132 SMs x 8).
    static uint32_t default_workers();

    // Empty counters and `capacity` cleared records, bound from first_binding on.
    void reset(uint32_t capacity, uint32_t first_binding);
    // The workers' uniforms: the capacity and the work items per workgroup per dispatch.
    void set_uniforms(unsigned program, uint32_t budget) const;
    // Dispatches `program` (`workers` groups) until no task is active and none is queued; an
    // error when the counters stop moving for thousands of rounds (a bug, not a long job).
    std::string drain(unsigned program, uint32_t workers, uint32_t& rounds, uint32_t& dispatches);
    bool overflowed() const;  // a push found the records full (the caller grows and redoes)
    uint32_t tasks() const;   // records pushed (at most the capacity)
    uint32_t capacity() const { return capacity_; }
    // Per record: its pop's sequence number, the workgroup that took it and its phase.
    void read_trace(GpuPoolLog& log) const;

  private:
    unsigned buffers_[3] = {};  // counters, records, trace
    uint32_t capacity_ = 0;
};

}  // namespace accelscope
