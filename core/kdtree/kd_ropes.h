#pragma once
// Ropes / neighbour links (MacDonald & Booth 1990; Havran, Bittner, Zara 1998; Popov, Guenther,
// Seidel, Slusallek 2007, section 3): for every leaf and each of its six faces, the smallest node
// whose voxel contains the whole face's outside neighbourhood, or kInvalidId when the face lies
// on the scene boundary. Built top-down: a child inherits its parent's ropes and gets its
// sibling for the face on the split plane; every rope is then pushed down as far as the node's
// voxel allows (Popov et al.'s optimisation: descend while the rope target's split plane does
// not cut the face), so the result is the smallest covering node.
// Face numbering: face = 2 * axis + (0: min side, 1: max side).
#include "core/kdtree/kd_node.h"

namespace accelscope {

// Fills tree.ropes and tree.voxels (one entry per node).
void build_ropes(KdTree& tree);

}  // namespace accelscope
