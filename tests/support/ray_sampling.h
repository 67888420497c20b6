#pragma once
// Ray sets the structure tests compare against brute force.
#include <glm/gtc/constants.hpp>
#include <random>
#include <vector>

#include "core/hybrid/sample_rays.h"
#include "core/render/camera.h"
#include "core/scene/scene.h"

namespace accelscope::test {

// Half the rays start anywhere in the (slightly enlarged) scene box with a uniform direction;
// the other half start outside the box and aim at a random point inside it. The hybrid decision's
// random sample (core/hybrid/sample_rays.h) is exactly this set.
inline std::vector<Ray> random_rays(const Aabb& bounds, size_t n, uint32_t seed) {
    return hybrid_random_rays(bounds, n, seed);
}

inline std::vector<Ray> camera_rays(const Aabb& bounds, uint32_t w, uint32_t h) {
    const Camera cam = Camera::benchmark(bounds);
    std::vector<Ray> rays;
    rays.reserve(size_t(w) * h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) rays.push_back(cam.primary_ray(x, y, w, h));
    return rays;
}

// Zero direction components, and rays at vertices and edge midpoints (the watertight test's cases).
inline std::vector<Ray> edge_rays(const Scene& scene, size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    const Aabb b = scene.bounds;
    std::vector<Ray> rays;
    for (size_t i = 0; i < n; ++i) {
        Ray r;
        r.origin = b.min + (b.max - b.min) * glm::vec3(u01(rng), u01(rng), u01(rng)) * 1.4f -
                   (b.max - b.min) * 0.2f;
        if (i % 2 == 0) {
            glm::vec3 d(0.0f);
            d[i / 2 % 3] = (i / 6) % 2 ? 1.0f : -1.0f;
            if (i % 4 == 0) d[(i / 2 + 1) % 3] = 0.5f;
            r.dir = d;
        } else {
            const Triangle& t = scene.triangles[rng() % scene.size()];
            r.dir = (i % 3 == 0 ? t.v1 : (t.v0 + t.v2) * 0.5f) - r.origin;
        }
        rays.push_back(r);
    }
    return rays;
}

}  // namespace accelscope::test
