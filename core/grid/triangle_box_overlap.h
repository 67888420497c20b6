#pragma once
// Exact triangle/box overlap by the separating axis theorem (Akenine-Moeller 2001, "Fast 3D
// Triangle-Box Overlap Testing"): 13 candidate axes: the 3 box normals, the triangle normal and
// the 9 cross products of the box normals with the triangle edges. Closed sets: touching counts.
#include <cmath>

#include "core/geometry/triangle.h"

namespace accelscope {

inline bool triangle_box_overlap(const Triangle& tri, const Aabb& box) {
    const glm::vec3 c = box.center();
    const glm::vec3 h = 0.5f * box.extent();
    const glm::vec3 v0 = tri.v0 - c, v1 = tri.v1 - c, v2 = tri.v2 - c;
    // Box normals: the triangle's bounding box against the box.
    for (int a = 0; a < 3; ++a) {
        const float lo = std::min(v0[a], std::min(v1[a], v2[a]));
        const float hi = std::max(v0[a], std::max(v1[a], v2[a]));
        if (lo > h[a] || hi < -h[a]) return false;
    }
    const glm::vec3 e[3] = {v1 - v0, v2 - v1, v0 - v2};
    // The nine edge cross products: axis = unit_a x e_i.
    for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 3; ++a) {
            glm::vec3 axis(0.0f);
            const int b = (a + 1) % 3, d = (a + 2) % 3;
            // unit_a x e = (component b gets -e[d], component d gets e[b])
            axis[b] = -e[i][d];
            axis[d] = e[i][b];
            const float p0 = glm::dot(axis, v0), p1 = glm::dot(axis, v1), p2 = glm::dot(axis, v2);
            const float r = h[b] * std::abs(axis[b]) + h[d] * std::abs(axis[d]);
            const float lo = std::min(p0, std::min(p1, p2));
            const float hi = std::max(p0, std::max(p1, p2));
            if (lo > r || hi < -r) return false;
        }
    }
    // Triangle plane.
    const glm::vec3 n = glm::cross(e[0], e[1]);
    const float dist = glm::dot(n, v0);
    const float r = h.x * std::abs(n.x) + h.y * std::abs(n.y) + h.z * std::abs(n.z);
    return !(std::abs(dist) > r);
}

}  // namespace accelscope
