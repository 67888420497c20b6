#pragma once
// Closed tessellated shapes for the procedural scenes, as indexed meshes: each vertex position is
// computed once and shared by all triangles around it, so the surfaces are watertight exactly
// (not just up to rounding) and a ray through a shared edge cannot slip through.
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace accelscope {

struct IndexedMesh {
    std::vector<glm::vec3> vertices;
    std::vector<glm::uvec3> triangles;
};

// Sphere of radius 1 from a cube whose faces are split into k x k quads (12 k^2 triangles) and
// projected with the tangent warp, which keeps the triangles close to one size (a UV sphere
// crowds them at the poles). Vertices are unit directions: scale them to bend it into a blob.
IndexedMesh cube_sphere(uint32_t k);
// Torus around the y axis: ring radius R, tube radius r, nu x nv quads.
IndexedMesh torus(float R, float r, uint32_t nu, uint32_t nv);
// Surface of revolution around the y axis of a profile (radius, y) running bottom to top; profile
// points with radius 0 become single pole vertices, so the surface is closed when both ends are.
IndexedMesh revolve(const std::vector<glm::vec2>& profile, uint32_t segments);
// Closed tube of radius r around the (p, q) torus knot, scaled to fit radius ~1.
IndexedMesh torus_knot_tube(int p, int q, uint32_t segments, uint32_t sides, float r);
// Axis-aligned closed box [lo, hi] (12 triangles).
IndexedMesh box(glm::vec3 lo, glm::vec3 hi);

// Adds `m` as a new mesh with one instance placed by `transform`; returns the instance index.
uint32_t add_indexed_mesh(Scene& s, const std::string& name, const IndexedMesh& m,
                          const glm::mat4& transform);

}  // namespace accelscope
