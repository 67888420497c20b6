#pragma once
// The binary BVH collapsed into a wide one (docs/algorithms.md section 7): at each wide node the
// child with the largest surface area is opened until W lanes are filled; a subtree of at most W
// triangles becomes one leaf, a single SIMD triangle block.
#include "core/bvh/bvh.h"
#include "core/geometry/triangle.h"
#include "core/wide/wide_bvh.h"

namespace accelscope {

// `tris` are the scene's triangles the binary BVH indexes. An empty BVH gives an empty tree.
template <int W>
WideBvh<W> collapse_bvh(const Bvh& bvh, const Triangle* tris);

}  // namespace accelscope
