#pragma once
// The reference intersector the tests compare every structure against: every triangle, same
// watertight test and tie rule (core/geometry/triangle.h) as the structures.
#include "core/brute_force_batch.h"  // brute_force_closest_batch: the same answers, SIMD, parallel
#include "core/scene/scene.h"

namespace accelscope {

inline bool brute_force_closest(const Scene& scene, const Ray& ray, Hit& hit) {
    const WatertightRay wr(ray);
    bool any = false;
    if (ray.tmax < hit.t) hit.t = ray.tmax;
    for (uint32_t i = 0; i < scene.triangles.size(); ++i) {
        TriangleHit th;
        if (intersect_triangle(wr, scene.triangles[i], ray.tmin, hit.t, th) &&
            closer(th.t, i, hit)) {
            hit = Hit{th.t, th.u, th.v, i};
            any = true;
        }
    }
    return any;
}

inline bool brute_force_any(const Scene& scene, const Ray& ray) {
    const WatertightRay wr(ray);
    for (const Triangle& tri : scene.triangles) {
        TriangleHit th;
        if (intersect_triangle(wr, tri, ray.tmin, ray.tmax, th)) return true;
    }
    return false;
}

}  // namespace accelscope
