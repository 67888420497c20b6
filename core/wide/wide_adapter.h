#pragma once
// The 4- and 8-wide BVHs as structure kinds (core/accel/structure_adapter.h): built by the binary
// builder the BVH parameters name, then collapsed (collapse.h).
#include "core/accel/structure_adapter.h"

namespace accelscope {

const StructureAdapter& bvh4_adapter();
const StructureAdapter& bvh8_adapter();

}  // namespace accelscope
