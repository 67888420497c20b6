#include "assets/procedural.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace accelscope {

Scene make_random_soup(uint32_t n, uint32_t seed) {
    Scene s;
    s.name = "procedural:soup:" + std::to_string(n);
    const uint32_t mesh = s.add_mesh("soup", n);
    const uint32_t inst = s.begin_instance(mesh, "soup", glm::mat4(1.0f));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f), off(-1.0f, 1.0f);
    // Triangle size ~ the mean spacing of n points in the unit cube, so the soup is neither
    // empty space nor a solid block.
    const float size = 2.0f / std::cbrt(float(std::max(1u, n)));
    for (uint32_t i = 0; i < n; ++i) {
        const glm::vec3 c(u01(rng), u01(rng), u01(rng));
        const glm::vec3 a = c + size * glm::vec3(off(rng), off(rng), off(rng));
        const glm::vec3 b = c + size * glm::vec3(off(rng), off(rng), off(rng));
        const glm::vec3 d = c + size * glm::vec3(off(rng), off(rng), off(rng));
        s.add_triangle(a, b, d, mesh, inst, i);
    }
    return s;
}

const std::vector<ProceduralInfo>& procedural_scenes() {
    // max_n bounds memory: ~50 bytes per triangle, so 20 M triangles is about 1 GiB.
    static const std::vector<ProceduralInfo> list = {
        {"default", 0,
         "the bundled default scene: spheres, a torus, a capsule and a teapot-like "
         "blob in a room (~60k triangles, y up)",
         0},
        {"soup", 10000, "uniform random triangle soup in the unit cube", 20'000'000},
        {"teapot-stadium", 100000,
         "a dense torus-knot tube (~N triangles, radius ~1) inside a stadium ~1000x larger",
         20'000'000},
        {"sphere", 20000, "a closed watertight sphere of ~N triangles (radius 1)", 20'000'000},
    };
    return list;
}

std::optional<Scene> make_procedural(const std::string& name, uint32_t n) {
    for (const auto& p : procedural_scenes()) {
        if (name != p.name) continue;
        const uint32_t count = std::min(n ? n : p.default_n, std::max(p.max_n, p.default_n));
        if (name == "default") return make_default_scene();
        if (name == "soup") return make_random_soup(count);
        if (name == "teapot-stadium") return make_teapot_in_stadium(count);
        if (name == "sphere") return make_sphere(count);
    }
    return std::nullopt;
}

}  // namespace accelscope
