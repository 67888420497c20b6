#pragma once
// The reference intersector the tests compare every structure against: every triangle, same
// watertight test and tie rule (core/geometry/triangle.h) as the structures.
#include "core/scene/scene.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <vector>

namespace accelscope {

inline bool brute_force_closest(const Scene& scene, const Ray& ray, Hit& hit) {
    const WatertightRay wr(ray);
    bool any = false;
    if (ray.tmax < hit.t) hit.t = ray.tmax;
    for (uint32_t i = 0; i < scene.triangles.size(); ++i) {
        TriangleHit th;
        if (intersect_triangle(wr, scene.triangles[i], ray.tmin, hit.t, th) && closer(th.t, i, hit)) {
            hit = Hit{th.t, th.u, th.v, i};
            any = true;
        }
    }
    return any;
}

// The same result for a batch of rays, faster: rays in blocks against cache-sized chunks of
// triangles. The closest hit is the minimum of (t, primitive id) over all hits, which does not
// depend on the order triangles are tested in, so this equals brute_force_closest per ray.
inline void brute_force_closest_batch(const Scene& scene, const std::vector<Ray>& rays,
                                      std::vector<Hit>& hits) {
    hits.assign(rays.size(), Hit{});
    constexpr size_t kRayBlock = 32, kTriChunk = 2048;
    const size_t n_blocks = (rays.size() + kRayBlock - 1) / kRayBlock;
    tbb::parallel_for(size_t(0), n_blocks, [&](size_t block) {
        const size_t r0 = block * kRayBlock, r1 = std::min(rays.size(), r0 + kRayBlock);
        std::vector<WatertightRay> wr;
        wr.reserve(r1 - r0);
        for (size_t r = r0; r < r1; ++r) {
            wr.emplace_back(rays[r]);
            hits[r].t = rays[r].tmax;
        }
        for (size_t c0 = 0; c0 < scene.size(); c0 += kTriChunk) {
            const size_t c1 = std::min(scene.size(), c0 + kTriChunk);
            for (size_t r = r0; r < r1; ++r) {
                Hit& best = hits[r];
                for (size_t i = c0; i < c1; ++i) {
                    TriangleHit th;
                    if (intersect_triangle(wr[r - r0], scene.triangles[i], rays[r].tmin, best.t, th) &&
                        closer(th.t, uint32_t(i), best))
                        best = Hit{th.t, th.u, th.v, uint32_t(i)};
                }
            }
        }
        for (size_t r = r0; r < r1; ++r)
            if (!hits[r].valid()) hits[r] = Hit{};
    });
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
