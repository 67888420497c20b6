#include <cmath>
#include <glm/gtc/constants.hpp>

#include "assets/procedural.h"
#include "assets/procedural_shapes.h"

namespace accelscope {
namespace {

// A stadium ~1000x the object: a ground disc and three tiers of stands rising outwards, a few
// hundred large triangles. Open (a bowl), which is what "teapot in a stadium" needs: huge empty
// boxes around a tiny dense cluster, the classic failure case of uniform grids and median splits
// (Havran; Haines' "teapot in a stadium").
IndexedMesh stadium_bowl(uint32_t segments) {
    const std::vector<glm::vec2> rings = {// (radius, height); the ground sits below the object
                                          {0.0f, -1.5f},    {400.0f, -1.5f},  {550.0f, 60.0f},
                                          {700.0f, 140.0f}, {850.0f, 230.0f}, {1000.0f, 330.0f}};
    IndexedMesh m;
    for (const glm::vec2& r : rings) {
        const uint32_t n = r.x == 0.0f ? 1 : segments;
        for (uint32_t s = 0; s < n; ++s) {
            const float a = glm::two_pi<float>() * float(s) / float(segments);
            m.vertices.emplace_back(r.x * std::cos(a), r.y, -r.x * std::sin(a));
        }
    }
    auto id = [&](size_t ring, uint32_t s) {
        return ring == 0 ? 0u : uint32_t(1 + (ring - 1) * segments + s % segments);
    };
    for (uint32_t s = 0; s < segments; ++s)
        m.triangles.emplace_back(id(0, 0), id(1, s), id(1, s + 1));
    for (size_t ring = 1; ring + 1 < rings.size(); ++ring) {
        for (uint32_t s = 0; s < segments; ++s) {
            m.triangles.emplace_back(id(ring, s), id(ring, s + 1), id(ring + 1, s + 1));
            m.triangles.emplace_back(id(ring, s), id(ring + 1, s + 1), id(ring + 1, s));
        }
    }
    return m;
}

}  // namespace

Scene make_teapot_in_stadium(uint32_t n) {
    Scene s;
    s.name = "procedural:teapot-stadium:" + std::to_string(n);
    // The dense object: a (2, 3) torus-knot tube of about n triangles (2 * segments * sides,
    // with segments = 8 * sides so the triangles are roughly square).
    const uint32_t sides = std::max(3u, uint32_t(std::lround(std::sqrt(double(n) / 16.0))));
    const uint32_t segments = std::max(8u, uint32_t(std::lround(double(n) / (2.0 * sides))));
    add_indexed_mesh(s, "knot", torus_knot_tube(2, 3, segments, sides, 0.1f), glm::mat4(1.0f));
    add_indexed_mesh(s, "stadium", stadium_bowl(64), glm::mat4(1.0f));
    return s;
}

}  // namespace accelscope
