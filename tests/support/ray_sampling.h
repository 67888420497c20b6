#pragma once
// Ray sets the structure tests compare against brute force.
#include "core/render/camera.h"
#include "core/scene/scene.h"

#include <glm/gtc/constants.hpp>

#include <random>
#include <vector>

namespace accelscope::test {

// Half the rays start anywhere in the (slightly enlarged) scene box with a uniform direction;
// the other half start outside the box and aim at a random point inside it.
inline std::vector<Ray> random_rays(const Aabb& bounds, size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    const glm::vec3 ext = bounds.extent();
    const float diag = glm::length(ext);
    auto point_in = [&](float grow) {
        return bounds.min - grow * ext + (1.0f + 2.0f * grow) * glm::vec3(u01(rng), u01(rng), u01(rng)) * ext;
    };
    auto sphere_dir = [&] {
        const float z = 2.0f * u01(rng) - 1.0f, phi = 2.0f * glm::pi<float>() * u01(rng);
        const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
    };
    std::vector<Ray> rays(n);
    for (size_t i = 0; i < n; ++i) {
        Ray& r = rays[i];
        if (i % 2 == 0) {
            r.origin = point_in(0.05f);
            r.dir = sphere_dir();
        } else {
            r.origin = bounds.center() + sphere_dir() * diag;
            r.dir = glm::normalize(point_in(0.0f) - r.origin);
        }
    }
    return rays;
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
