#include "core/stepper/ray_plane.h"

#include <algorithm>
#include <cmath>

namespace accelscope {

RayPlane make_ray_plane(const Ray& ray, const glm::vec3& up, float angle) {
    RayPlane p;
    p.origin = ray.origin;
    p.dir_length = glm::length(ray.dir);
    p.u = ray.dir / p.dir_length;
    // The up vector's part across the ray; a ray along up takes the axis most across it.
    glm::vec3 w = up - glm::dot(up, p.u) * p.u;
    if (glm::length(w) < 1e-6f * std::max(glm::length(up), 1.0f)) {
        const glm::vec3 a = glm::abs(p.u);
        const glm::vec3 axis = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0)
                               : a.y <= a.z             ? glm::vec3(0, 1, 0)
                                                        : glm::vec3(0, 0, 1);
        w = axis - glm::dot(axis, p.u) * p.u;
    }
    const glm::vec3 v0 = glm::normalize(w), n0 = glm::cross(p.u, v0);
    // Turned about the ray: v stays across it.
    p.v = std::cos(angle) * v0 + std::sin(angle) * n0;
    p.normal = glm::cross(p.u, p.v);
    return p;
}

glm::vec2 to_plane(const RayPlane& p, const glm::vec3& point) {
    const glm::vec3 d = point - p.origin;
    return {glm::dot(d, p.u), glm::dot(d, p.v)};
}

glm::vec3 from_plane(const RayPlane& p, const glm::vec2& point) {
    return p.origin + point.x * p.u + point.y * p.v;
}

std::vector<glm::vec2> box_section(const RayPlane& p, const Aabb& box) {
    if (!(box.min.x <= box.max.x && box.min.y <= box.max.y && box.min.z <= box.max.z)) return {};
    glm::vec3 corner[8];
    double dist[8];
    for (int i = 0; i < 8; ++i) {
        corner[i] = glm::vec3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                              i & 4 ? box.max.z : box.min.z);
        // In double: a corner on the plane is found as on it, not on either side by rounding.
        const glm::dvec3 d = glm::dvec3(corner[i]) - glm::dvec3(p.origin);
        dist[i] = d.x * double(p.normal.x) + d.y * double(p.normal.y) + d.z * double(p.normal.z);
    }
    std::vector<glm::vec2> pts;
    for (int i = 0; i < 8; ++i)
        if (dist[i] == 0.0) pts.push_back(to_plane(p, corner[i]));
    // The 12 edges: corners differing in one bit.
    for (int i = 0; i < 8; ++i)
        for (int bit = 1; bit < 8; bit <<= 1) {
            const int j = i | bit;
            if (j == i) continue;
            if ((dist[i] < 0.0 && dist[j] > 0.0) || (dist[i] > 0.0 && dist[j] < 0.0)) {
                const double s = dist[i] / (dist[i] - dist[j]);
                const glm::dvec3 a(corner[i]), b(corner[j]);
                pts.push_back(to_plane(p, glm::vec3(a + (b - a) * s)));
            }
        }
    if (pts.size() < 3) return {};
    glm::vec2 c(0.0f);
    for (const glm::vec2& q : pts) c += q;
    c /= float(pts.size());
    std::sort(pts.begin(), pts.end(), [c](const glm::vec2& a, const glm::vec2& b) {
        return std::atan2(a.y - c.y, a.x - c.x) < std::atan2(b.y - c.y, b.x - c.x);
    });
    // Repeated vertices (a corner on the plane is also where its edges cross it).
    const float eps = 1e-6f * std::max(1.0f, glm::length(box.max - box.min));
    std::vector<glm::vec2> out;
    for (const glm::vec2& q : pts)
        if (out.empty() || glm::length(q - out.back()) > eps) out.push_back(q);
    while (out.size() > 1 && glm::length(out.front() - out.back()) <= eps) out.pop_back();
    if (out.size() < 2) return {};
    return out;
}

}  // namespace accelscope
