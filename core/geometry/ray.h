#pragma once
// Rays, hits and the conservative ray/box slab test (Ize 2013, "Robust BVH Ray Traversal").
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/geometry/aabb.h"
#include "core/geometry/slab_scale.h"

namespace accelscope {

inline constexpr uint32_t kInvalidId = 0xffffffffu;

struct Ray {
    glm::vec3 origin{0.0f};
    float tmin = 0.0f;
    glm::vec3 dir{0.0f, 0.0f, 1.0f};
    float tmax = std::numeric_limits<float>::infinity();
};

struct Hit {
    float t = std::numeric_limits<float>::infinity();
    float u = 0.0f, v = 0.0f;    // barycentrics of vertices 1 and 2
    uint32_t prim = kInvalidId;  // scene triangle index
    bool valid() const { return prim != kInvalidId; }
};

// Per-ray data for the slab test, computed once per ray.
struct RayBoxPrecomp {
    glm::vec3 origin;
    glm::vec3 inv_dir;
    int dir_neg[3];

    explicit RayBoxPrecomp(const Ray& r) : origin(r.origin) {
        for (int a = 0; a < 3; ++a) {
            // 1/0 = +-inf is what the slab test wants; keep the sign of a zero component.
            inv_dir[a] = 1.0f / r.dir[a];
            dir_neg[a] = std::signbit(r.dir[a]) ? 1 : 0;
        }
    }
};

// Returns true when [tmin, tmax] overlaps the box; t_enter/t_exit receive the clipped interval.
// NaNs (0 * inf when the origin lies on a slab plane and the direction is 0 on that axis) are
// absorbed by the argument order of the min/max below: std::max(a, NaN) returns a.
inline bool intersect_box(const RayBoxPrecomp& r, const glm::vec3& bmin, const glm::vec3& bmax,
                          float tmin, float tmax, float& t_enter, float& t_exit) {
    const glm::vec3 b[2] = {bmin, bmax};
    float t0 = tmin, t1 = tmax;
    for (int a = 0; a < 3; ++a) {
        const float tn = (b[r.dir_neg[a]][a] - r.origin[a]) * r.inv_dir[a];
        const float tf = (b[1 - r.dir_neg[a]][a] - r.origin[a]) * r.inv_dir[a] * kSlabFarScale;
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
    }
    t_enter = t0;
    t_exit = t1;
    return t0 <= t1;
}

}  // namespace accelscope
