#pragma once
// The plane of the ray-plane diagram (issue 19; docs/algorithms.md section 9): the 2D figure the
// lecture slides draw of one traversal step. The plane holds the ray and, at angle 0, the camera's
// up vector; `angle` turns it about the ray. Plane coordinates: x along the ray from its origin (x
// = t |d|), y across it. Boxes, kd voxels and grid cells are drawn as their cross-sections.
#include <glm/glm.hpp>
#include <vector>

#include "core/geometry/aabb.h"
#include "core/geometry/ray.h"

namespace accelscope {

struct RayPlane {
    glm::vec3 origin{0.0f};              // the ray's origin: the diagram's (0, 0)
    glm::vec3 u{1.0f, 0.0f, 0.0f};       // the ray's direction, normalised: the diagram's x
    glm::vec3 v{0.0f, 1.0f, 0.0f};       // in the plane, perpendicular to u: the diagram's y
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // u x v
    float dir_length = 1.0f;             // |d|: the point at t lies at x = t |d|
};

// The plane through `ray` holding `up` (or, where up is along the ray, another axis), turned by
// `angle` radians about the ray. The ray's direction must not be zero.
RayPlane make_ray_plane(const Ray& ray, const glm::vec3& up, float angle);

glm::vec2 to_plane(const RayPlane& p, const glm::vec3& point);
glm::vec3 from_plane(const RayPlane& p, const glm::vec2& point);

// The box's cross-section by the plane: a convex polygon in plane coordinates, counter-clockwise,
// without repeated vertices; empty where the plane misses the box (or only touches a corner),
// all of a face where the plane holds one; two points (a segment) where it crosses a flat box (a
// kd-tree's split plane) or only touches an edge.
std::vector<glm::vec2> box_section(const RayPlane& p, const Aabb& box);

}  // namespace accelscope
