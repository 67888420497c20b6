#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "assets/procedural.h"
#include "assets/procedural_shapes.h"

namespace accelscope {
namespace {

glm::mat4 at(glm::vec3 p, float scale = 1.0f) {
    return glm::scale(glm::translate(glm::mat4(1.0f), p), glm::vec3(scale));
}

// A teapot-like body: a squat vase revolved around y, closed at both poles.
IndexedMesh pot_body(uint32_t rings, uint32_t segments) {
    std::vector<glm::vec2> profile;
    profile.push_back({0.0f, 0.0f});
    for (uint32_t i = 0; i <= rings; ++i) {
        const float t = float(i) / float(rings);  // 0 bottom .. 1 rim of the lid
        const float belly = std::sin(3.14159265f * (0.15f + 0.8f * t));
        profile.push_back({0.35f + 0.65f * belly - 0.25f * t * t, 1.1f * t});
    }
    profile.push_back({0.12f, 1.18f});  // knob on the lid
    profile.push_back({0.0f, 1.25f});
    return revolve(profile, segments);
}

// A capsule of radius r and straight length len, axis y, centred at the origin.
IndexedMesh capsule(float r, float len, uint32_t cap_rings, uint32_t segments) {
    std::vector<glm::vec2> profile;
    for (uint32_t i = 0; i <= cap_rings; ++i) {  // bottom hemisphere, pole first
        const float a = -1.57079633f + 1.57079633f * float(i) / float(cap_rings);
        profile.push_back({i == 0 ? 0.0f : r * std::cos(a), -0.5f * len + r * std::sin(a)});
    }
    for (uint32_t i = 0; i <= cap_rings; ++i) {  // top hemisphere, pole last
        const float a = 1.57079633f * float(i) / float(cap_rings);
        profile.push_back({i == cap_rings ? 0.0f : r * std::cos(a), 0.5f * len + r * std::sin(a)});
    }
    return revolve(profile, segments);
}

}  // namespace

Scene make_default_scene() {
    Scene s;
    s.name = "procedural:default";
    // The room: 10 x 6 x 10, floor at y = 0, y up, open towards +z like a Cornell box so a camera
    // outside looks in. Walls are thin closed boxes, so every surface has two sides. The boxes
    // interpenetrate with staggered extents so that no two faces are coplanar and overlapping:
    // coincident faces would give rays exact ties between primitives, which makes "the nearest
    // hit" ambiguous and the default scene a bad reference for comparing traversals.
    const float w = 5.0f, h = 6.0f, t = 0.1f;
    const glm::mat4 id(1.0f);
    add_indexed_mesh(s, "floor", box({-w - 2 * t, -t, -w - 2 * t}, {w + 2 * t, 0.0f, w + t}), id);
    add_indexed_mesh(s, "ceiling", box({-w - 2 * t, h, -w - 2 * t}, {w + 2 * t, h + t, w + t}), id);
    add_indexed_mesh(s, "back wall",
                     box({-w - 1.5f * t, -0.5f * t, -w - t}, {w + 1.5f * t, h + 0.5f * t, -w}), id);
    add_indexed_mesh(s, "left wall", box({-w - t, -0.5f * t, -w - 0.5f * t}, {-w, h + 0.5f * t, w}),
                     id);
    add_indexed_mesh(s, "right wall", box({w, -0.5f * t, -w - 0.5f * t}, {w + t, h + 0.5f * t, w}),
                     id);

    // Spheres of several sizes and densities: big and smooth, small and coarse.
    add_indexed_mesh(s, "large sphere", cube_sphere(36), at({-2.2f, 1.52f, -1.8f}, 1.5f));
    add_indexed_mesh(s, "medium sphere", cube_sphere(22), at({1.8f, 0.83f, 1.5f}, 0.8f));
    add_indexed_mesh(s, "small sphere", cube_sphere(12), at({0.2f, 0.43f, 2.8f}, 0.4f));
    add_indexed_mesh(s, "hanging sphere", cube_sphere(8), at({0.5f, 4.6f, -1.0f}, 0.25f));
    // A torus standing upright (rotated about x) and a capsule leaning on the right wall.
    add_indexed_mesh(s, "torus", torus(0.9f, 0.3f, 128, 48),
                     glm::rotate(at({2.6f, 1.2f, -2.4f}), 1.2f, glm::vec3(1.0f, 0.0f, 0.0f)));
    add_indexed_mesh(s, "capsule", capsule(0.45f, 1.6f, 24, 64),
                     glm::rotate(at({4.2f, 1.5f, 0.5f}), 0.3f, glm::vec3(0.0f, 0.0f, 1.0f)));
    // The teapot-like blob: body, a torus handle and a tapered spout, three closed pieces that
    // overlap like a real teapot's parts.
    const glm::mat4 pot = at({-1.2f, 0.02f, 1.8f}, 1.1f);  // lifted: no face on the floor plane
    add_indexed_mesh(s, "pot body", pot_body(64, 96), pot);
    add_indexed_mesh(s, "pot handle", torus(0.4f, 0.08f, 64, 24),
                     glm::rotate(pot * at({-0.95f, 0.6f, 0.0f}), 1.5708f, glm::vec3(1, 0, 0)));
    add_indexed_mesh(
        s, "pot spout",
        revolve({{0.0f, 0.0f}, {0.16f, 0.0f}, {0.11f, 0.4f}, {0.07f, 0.8f}, {0.0f, 0.8f}}, 32),
        glm::rotate(pot * at({0.8f, 0.35f, 0.0f}), -0.9f, glm::vec3(0, 0, 1)));
    return s;
}

}  // namespace accelscope
