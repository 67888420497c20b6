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

}  // namespace accelscope::test
