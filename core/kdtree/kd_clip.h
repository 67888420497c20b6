#pragma once
// "Perfect splits" (Havran 2000; Wald & Havran 2006, section 4.3): the box of a triangle clipped
// to a voxel, by Sutherland-Hodgman clipping of the triangle polygon against the six planes of
// the voxel (in double precision), rather than the intersection of the triangle's box with it.
#include "core/geometry/triangle.h"

namespace accelscope {

// The box of (triangle intersected with voxel), rounded outward to float and clamped to the voxel;
// an empty box when the triangle does not touch the voxel. A triangle that only touches the
// voxel's boundary gives a degenerate (flat) box on that boundary.
Aabb clip_triangle_to_box(const Triangle& tri, const Aabb& voxel);

}  // namespace accelscope
