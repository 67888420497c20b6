#pragma once
// Triangles and the watertight ray/triangle test of Woop, Benthin and Wald (JCGT 2013),
// two-sided: rays through a shared edge or vertex of a closed mesh hit at least one triangle.
#include <cmath>

#include "core/geometry/ray.h"

namespace accelscope {

struct Triangle {
    glm::vec3 v0, v1, v2;

    Aabb bounds() const {
        Aabb b;
        b.grow(v0);
        b.grow(v1);
        b.grow(v2);
        return b;
    }
    glm::vec3 centroid() const { return (v0 + v1 + v2) * (1.0f / 3.0f); }
    glm::vec3 geometric_normal() const { return glm::cross(v1 - v0, v2 - v0); }  // unnormalised
    float area() const { return 0.5f * glm::length(geometric_normal()); }
};

// Per-ray constants of the watertight test (paper, section 3: dimension permutation and shear).
struct WatertightRay {
    glm::vec3 origin;
    int kx, ky, kz;
    float sx, sy, sz;

    explicit WatertightRay(const Ray& r) : origin(r.origin) {
        const glm::vec3 ad = glm::abs(r.dir);
        kz = (ad.x >= ad.y && ad.x >= ad.z) ? 0 : (ad.y >= ad.z ? 1 : 2);
        kx = (kz + 1) % 3;
        ky = (kx + 1) % 3;
        // Swap to preserve the winding so the sign of the edge functions stays meaningful.
        if (r.dir[kz] < 0.0f) std::swap(kx, ky);
        sx = r.dir[kx] / r.dir[kz];
        sy = r.dir[ky] / r.dir[kz];
        sz = 1.0f / r.dir[kz];
        // A shear or scale constant below the normal float range has lost its precision (a
        // direction component 1e-45 times the dominant one, fuzz_trace): the test is then done in
        // double, which all structures and the SIMD kernels' fallback share.
        precise = subnormal(sx) || subnormal(sy) || subnormal(sz);
        if (precise) {
            dsx = double(r.dir[kx]) / double(r.dir[kz]);
            dsy = double(r.dir[ky]) / double(r.dir[kz]);
            dsz = 1.0 / double(r.dir[kz]);
        }
    }
    static bool subnormal(float x) {
        return x != 0.0f && std::abs(x) < std::numeric_limits<float>::min();
    }
    bool precise = false;
    double dsx = 0.0, dsy = 0.0, dsz = 0.0;
};

struct TriangleHit {
    float t, u, v;  // u, v: barycentric weights of v1 and v2
};

// The test in double, for rays whose float shear constants are subnormal (WatertightRay).
inline bool intersect_triangle_double(const WatertightRay& r, const Triangle& tri, float tmin,
                                      float tmax, TriangleHit& out) {
    const glm::dvec3 a = glm::dvec3(tri.v0) - glm::dvec3(r.origin);
    const glm::dvec3 b = glm::dvec3(tri.v1) - glm::dvec3(r.origin);
    const glm::dvec3 c = glm::dvec3(tri.v2) - glm::dvec3(r.origin);
    const double ax = a[r.kx] - r.dsx * a[r.kz], ay = a[r.ky] - r.dsy * a[r.kz];
    const double bx = b[r.kx] - r.dsx * b[r.kz], by = b[r.ky] - r.dsy * b[r.kz];
    const double cx = c[r.kx] - r.dsx * c[r.kz], cy = c[r.ky] - r.dsy * c[r.kz];
    const double u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
    const double det = u + v + w;
    if (det == 0.0) return false;
    const double t_scaled = r.dsz * (u * a[r.kz] + v * b[r.kz] + w * c[r.kz]);
    const float t = static_cast<float>(t_scaled / det);
    if (!(t >= tmin) || !(t <= tmax)) return false;
    out.t = t;
    out.u = static_cast<float>(v / det);
    out.v = static_cast<float>(w / det);
    return true;
}

// Hit when t lies in [tmin, tmax] (inclusive; the caller breaks ties at equal t).
inline bool intersect_triangle(const WatertightRay& r, const Triangle& tri, float tmin, float tmax,
                               TriangleHit& out) {
    if (r.precise) return intersect_triangle_double(r, tri, tmin, tmax, out);
    const glm::vec3 a = tri.v0 - r.origin;
    const glm::vec3 b = tri.v1 - r.origin;
    const glm::vec3 c = tri.v2 - r.origin;
    const float ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
    const float bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
    const float cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];
    float u = cx * by - cy * bx;
    float v = ax * cy - ay * cx;
    float w = bx * ay - by * ax;
    // An edge function of exactly 0 is where float rounding could open a crack: redo it in double
    // (paper, section 3.3).
    if (u == 0.0f || v == 0.0f || w == 0.0f) {
        u = static_cast<float>(double(cx) * double(by) - double(cy) * double(bx));
        v = static_cast<float>(double(ax) * double(cy) - double(ay) * double(cx));
        w = static_cast<float>(double(bx) * double(ay) - double(by) * double(ax));
    }
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
    float det = u + v + w;
    if (det == 0.0f) return false;
    const float az = r.sz * a[r.kz], bz = r.sz * b[r.kz], cz = r.sz * c[r.kz];
    float t_scaled = u * az + v * bz + w * cz;
    if (det < 0.0f) {  // two-sided: flip to a positive determinant
        det = -det;
        t_scaled = -t_scaled;
    }
    // Cheap rejection on the scaled distance first (slightly widened so that it never rejects
    // what the exact comparison below would accept), then the decision on the rounded t itself:
    // every caller then compares the same float t values, so ties at equal t are resolved the
    // same way whatever order a structure tests the triangles in.
    if (!(t_scaled >= tmin * det * (1.0f - 1e-6f) - 1e-30f) ||
        !(t_scaled <= tmax * det * (1.0f + 1e-6f)))
        return false;
    const float inv_det = 1.0f / det;
    const float t = t_scaled * inv_det;
    if (!(t >= tmin) || !(t <= tmax)) return false;
    const float sign = (u + v + w) < 0.0f ? -1.0f : 1.0f;
    out.t = t;
    out.u = sign * v * inv_det;
    out.v = sign * w * inv_det;
    return true;
}

// The closest-hit tie rule every intersector shares: a smaller t wins; at equal t the smaller
// primitive id wins, so brute force, BVHs and Embree comparisons agree on coplanar overlaps.
inline bool closer(float t, uint32_t prim, const Hit& best) {
    return t < best.t || (t == best.t && prim < best.prim);
}

}  // namespace accelscope
