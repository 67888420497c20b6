#include "assets/procedural_shapes.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <unordered_map>

namespace accelscope {
namespace {

// Quad (a, b, c, d) counter-clockwise -> two triangles.
void quad(IndexedMesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    m.triangles.emplace_back(a, b, c);
    m.triangles.emplace_back(a, c, d);
}

}  // namespace

IndexedMesh cube_sphere(uint32_t k) {
    IndexedMesh m;
    k = std::max(1u, k);
    // Lattice points on the cube surface, keyed by integer coordinates: the 12 cube edges and
    // 8 corners are shared between faces by key, so each position is computed exactly once.
    std::unordered_map<uint64_t, uint32_t> index;
    auto vertex = [&](uint32_t i, uint32_t j, uint32_t l) {
        const uint64_t key = (uint64_t(i) << 42) | (uint64_t(j) << 21) | l;
        auto [it, inserted] = index.try_emplace(key, uint32_t(m.vertices.size()));
        if (inserted) {
            auto warp = [&](uint32_t c) {
                return std::tan(glm::quarter_pi<float>() * (2.0f * float(c) / float(k) - 1.0f));
            };
            m.vertices.push_back(glm::normalize(glm::vec3(warp(i), warp(j), warp(l))));
        }
        return it->second;
    };
    for (int axis = 0; axis < 3; ++axis) {
        for (uint32_t side : {0u, k}) {
            for (uint32_t u = 0; u < k; ++u) {
                for (uint32_t v = 0; v < k; ++v) {
                    auto at = [&](uint32_t a, uint32_t b) {
                        uint32_t c[3];
                        c[axis] = side;
                        c[(axis + 1) % 3] = a;
                        c[(axis + 2) % 3] = b;
                        return vertex(c[0], c[1], c[2]);
                    };
                    uint32_t q[4] = {at(u, v), at(u + 1, v), at(u + 1, v + 1), at(u, v + 1)};
                    // The far side of each axis sees the quad mirrored: flip to keep it outward.
                    if (side == 0) std::swap(q[1], q[3]);
                    quad(m, q[0], q[1], q[2], q[3]);
                }
            }
        }
    }
    return m;
}

IndexedMesh torus(float R, float r, uint32_t nu, uint32_t nv) {
    IndexedMesh m;
    nu = std::max(3u, nu);
    nv = std::max(3u, nv);
    for (uint32_t i = 0; i < nu; ++i) {
        const float u = glm::two_pi<float>() * float(i) / float(nu);
        for (uint32_t j = 0; j < nv; ++j) {
            const float v = glm::two_pi<float>() * float(j) / float(nv);
            const float ring = R + r * std::cos(v);
            m.vertices.emplace_back(ring * std::cos(u), r * std::sin(v), -ring * std::sin(u));
        }
    }
    auto id = [&](uint32_t i, uint32_t j) { return (i % nu) * nv + (j % nv); };
    for (uint32_t i = 0; i < nu; ++i)
        for (uint32_t j = 0; j < nv; ++j)
            quad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
    return m;
}

IndexedMesh revolve(const std::vector<glm::vec2>& profile, uint32_t segments) {
    IndexedMesh m;
    segments = std::max(3u, segments);
    // ring[k] = first vertex of profile point k; a pole has one vertex, a ring `segments`.
    std::vector<uint32_t> first(profile.size());
    std::vector<bool> pole(profile.size());
    for (size_t k = 0; k < profile.size(); ++k) {
        first[k] = uint32_t(m.vertices.size());
        pole[k] = profile[k].x == 0.0f;
        const uint32_t n = pole[k] ? 1 : segments;
        for (uint32_t s = 0; s < n; ++s) {
            const float a = glm::two_pi<float>() * float(s) / float(segments);
            m.vertices.emplace_back(profile[k].x * std::cos(a), profile[k].y,
                                    -profile[k].x * std::sin(a));
        }
    }
    auto id = [&](size_t k, uint32_t s) { return pole[k] ? first[k] : first[k] + s % segments; };
    for (size_t k = 0; k + 1 < profile.size(); ++k) {
        for (uint32_t s = 0; s < segments; ++s) {
            const uint32_t a = id(k, s), b = id(k, s + 1), c = id(k + 1, s + 1), d = id(k + 1, s);
            // Counter-clockwise seen from outside: angle grows counter-clockwise around +y.
            if (pole[k] && pole[k + 1]) continue;
            if (pole[k])
                m.triangles.emplace_back(a, c, d);
            else if (pole[k + 1])
                m.triangles.emplace_back(a, b, c);
            else
                quad(m, a, b, c, d);
        }
    }
    return m;
}

IndexedMesh torus_knot_tube(int p, int q, uint32_t segments, uint32_t sides, float r) {
    IndexedMesh m;
    segments = std::max(8u, segments);
    sides = std::max(3u, sides);
    // (p, q) torus knot on a torus of radii 2 and 1, scaled by 1/3 so it fits radius ~1.
    auto curve = [&](double t) {
        const double rr = 2.0 + std::cos(q * t);
        return glm::dvec3(rr * std::cos(p * t), -std::sin(q * t), rr * std::sin(p * t)) / 3.0;
    };
    const double two_pi = glm::two_pi<double>(), h = two_pi / segments * 0.25;
    for (uint32_t i = 0; i < segments; ++i) {
        const double t = two_pi * i / segments;
        // Frenet frame from central differences: periodic in t (the curvature of a torus knot
        // never vanishes), so the tube closes on itself without a twist at the seam.
        const glm::dvec3 c = curve(t), a = curve(t + h), b = curve(t - h);
        const glm::dvec3 T = glm::normalize(a - b);
        const glm::dvec3 acc = a - 2.0 * c + b;
        const glm::dvec3 N = glm::normalize(acc - glm::dot(acc, T) * T);
        const glm::dvec3 B = glm::cross(T, N);
        for (uint32_t j = 0; j < sides; ++j) {
            const double v = two_pi * j / sides;
            m.vertices.emplace_back(c + double(r) * (std::cos(v) * N + std::sin(v) * B));
        }
    }
    auto id = [&](uint32_t i, uint32_t j) { return (i % segments) * sides + (j % sides); };
    for (uint32_t i = 0; i < segments; ++i)
        for (uint32_t j = 0; j < sides; ++j)
            quad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
    return m;
}

IndexedMesh box(glm::vec3 lo, glm::vec3 hi) {
    IndexedMesh m;
    for (int i = 0; i < 8; ++i)
        m.vertices.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    // Corner bits: x = 1, y = 2, z = 4; faces counter-clockwise seen from outside.
    quad(m, 0, 4, 6, 2);  // -x
    quad(m, 1, 3, 7, 5);  // +x
    quad(m, 0, 1, 5, 4);  // -y
    quad(m, 2, 6, 7, 3);  // +y
    quad(m, 0, 2, 3, 1);  // -z
    quad(m, 4, 5, 7, 6);  // +z
    return m;
}

uint32_t add_indexed_mesh(Scene& s, const std::string& name, const IndexedMesh& m,
                          const glm::mat4& transform) {
    const uint32_t mesh = s.add_mesh(name, uint32_t(m.triangles.size()));
    const uint32_t inst = s.begin_instance(mesh, name, transform);
    std::vector<glm::vec3> world(m.vertices.size());
    for (size_t i = 0; i < world.size(); ++i)
        world[i] = glm::vec3(transform * glm::vec4(m.vertices[i], 1.0f));
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        const glm::uvec3& tri = m.triangles[t];
        s.add_triangle(world[tri.x], world[tri.y], world[tri.z], mesh, inst, uint32_t(t));
    }
    return inst;
}

}  // namespace accelscope
