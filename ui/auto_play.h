#pragma once
// Auto-play of the stepper's and the replay's position: `speed` events per second, the whole
// events of each frame's dt applied and the fraction carried over in `clock`; it stops at `end`.
#include <algorithm>
#include <cstddef>

namespace accelscope {

inline void advance_auto_play(bool& playing, double& clock, float speed, double dt,
                              size_t& position, size_t end) {
    if (!playing) return;
    clock += dt * double(speed);
    const auto advance = size_t(clock);
    clock -= double(advance);
    position = std::min(end, position + advance);
    if (position == end) playing = false;
}

}  // namespace accelscope
