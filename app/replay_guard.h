#pragma once
// The BHH13 optimisation replay works on BVHs only (ALGORITHMS.md section 5): a recording asked
// for while a kd-tree or a grid is active is refused with a message instead of being attempted.
#include "ui/explorer_state.h"

namespace accelscope {

// True, after logging "replay: the active structure is a kd-tree; BHH13 optimises BVHs", when a
// structure is active and it is not a BVH.
bool replay_refused(ExplorerState& state);

}  // namespace accelscope
