#include "core/bvh/build/gpu_pool_log.h"

#include <algorithm>
#include <unordered_set>

namespace accelscope {

GpuPoolTimeline pool_timeline(const GpuPoolLog& log, uint32_t windows) {
    GpuPoolTimeline t;
    const size_t n = std::min({log.sequence.size(), log.workgroup.size(), log.phase.size()});
    if (n == 0 || windows == 0) return t;
    const uint32_t last = *std::max_element(log.sequence.begin(), log.sequence.begin() + n);
    const double width = double(last + 1) / double(windows);
    t.clock.resize(windows);
    t.small.assign(windows, 0.0);
    t.bin.assign(windows, 0.0);
    t.partition.assign(windows, 0.0);
    t.workers.assign(windows, 0.0);
    std::vector<std::unordered_set<uint32_t>> busy(windows);
    for (uint32_t w = 0; w < windows; ++w) t.clock[w] = (double(w) + 0.5) * width;
    for (size_t i = 0; i < n; ++i) {
        const uint32_t w = std::min(windows - 1, uint32_t(double(log.sequence[i]) / width));
        (log.phase[i] == GpuPoolLog::Small ? t.small
         : log.phase[i] == GpuPoolLog::Bin ? t.bin
                                           : t.partition)[w] += 1.0;
        busy[w].insert(log.workgroup[i]);
    }
    for (uint32_t w = 0; w < windows; ++w) t.workers[w] = double(busy[w].size());
    return t;
}

}  // namespace accelscope
