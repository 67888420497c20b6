#include "app/replay_guard.h"

#include <string>

namespace accelscope {

bool replay_refused(ExplorerState& state) {
    const BuiltStructure* active = state.structures.active();
    if (!active || active->kind == StructureKind::Bvh) return false;
    const std::string kind = active->kind == StructureKind::Kdtree ? "a kd-tree" : "a grid";
    state.log.error("replay: the active structure is " + kind + "; BHH13 optimises BVHs");
    return true;
}

}  // namespace accelscope
