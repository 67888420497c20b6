#include "core/hybrid/sample_rays.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <random>

#include "core/render/camera.h"
#include "core/render/ray_gen.h"

namespace accelscope {

std::vector<Ray> hybrid_random_rays(const Aabb& bounds, size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    const glm::vec3 ext = bounds.extent();
    const float diag = glm::length(ext);
    auto point_in = [&](float grow) {
        return bounds.min - grow * ext +
               (1.0f + 2.0f * grow) * glm::vec3(u01(rng), u01(rng), u01(rng)) * ext;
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

void primary_image_size(uint64_t n, uint32_t& width, uint32_t& height) {
    const double w = std::max(1.0, std::round(std::sqrt(double(n) * 1.6)));
    width = uint32_t(std::min(w, 1e9));
    height = uint32_t(std::clamp(std::round(double(n) / w), 1.0, 1e9));
}

std::vector<Ray> hybrid_sample_rays(const Aabb& bounds, HybridRayKind kind, size_t n,
                                    uint32_t seed) {
    if (kind == HybridRayKind::Random) return hybrid_random_rays(bounds, n, seed);
    uint32_t w, h;
    primary_image_size(n, w, h);
    return make_primary_rays(Camera::benchmark(bounds), w, h);
}

}  // namespace accelscope
