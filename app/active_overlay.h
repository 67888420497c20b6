#pragma once
// The box overlay shows the active structure of any kind: a BVH's node boxes, a kd-tree's split
// planes and leaf voxels, a grid's non-empty cells coloured by reference count
// (core/accel/overlay_nodes.h).
#include <cstdint>

#include "render/scene_view.h"
#include "ui/explorer_state.h"

namespace accelscope {

// Uploads the active structure's node table (none: no boxes); tree_depth = its deepest node.
void show_active(const ExplorerState& state, SceneView& view, uint32_t& tree_depth);

}  // namespace accelscope
