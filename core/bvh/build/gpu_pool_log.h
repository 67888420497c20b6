#pragma once
// What VBHH13's task pool did during a gpu-sah build (render/gpu_sah.h; issue 18): per task record
// in push order, the pop's sequence number (the pool's clock), the workgroup that took it and its
// phase; per node the phase kind that built it. The Statistics panel plots it.
#include <cstdint>
#include <vector>

namespace accelscope {

struct GpuPoolLog {
    enum Phase : uint8_t { Small = 0, Bin = 1, Partition = 2 };  // the shader's PHASE_*
    uint32_t rounds = 0;                                         // dispatches of the workers
    uint32_t tasks = 0;                                          // task records pushed
    uint32_t grows = 0;    // times the task buffer was too small and the build was redone
    uint32_t workers = 0;  // persistent workgroups per dispatch
    std::vector<uint32_t> sequence, workgroup;  // per record
    std::vector<uint8_t> phase;                 // per record
    std::vector<uint8_t> node_phase;            // per node: Small, or Bin (a large node)
};

// The records in `windows` equal slices of the pool's clock: per slice the records started in
// each phase, and how many distinct workgroups started one (the workers busy then).
struct GpuPoolTimeline {
    std::vector<double> clock;                  // the slice's middle, in pops
    std::vector<double> small, bin, partition;  // records started per slice
    std::vector<double> workers;                // distinct workgroups per slice
};
GpuPoolTimeline pool_timeline(const GpuPoolLog& log, uint32_t windows);

}  // namespace accelscope
