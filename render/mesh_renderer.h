#pragma once
// Rasterises the scene's triangle soup: flat or smooth shading with a headlight, optional wireframe
// drawn as a second pass (glPolygonMode lines over a polygon-offset fill, so lines win the depth
// test). Smooth shading reads per-vertex normals computed once at upload (smooth_normals).
#include "core/scene/scene.h"
#include "render/shader_program.h"

#include <glm/glm.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace accelscope {

// One normal per triangle corner (3 per triangle, in triangle order): the area-weighted average of
// the face normals of all triangles with a corner at the same position (bit-exact), normalised; a
// corner whose average vanishes gets its own face's normal.
std::vector<glm::vec3> smooth_normals(const Scene& scene);

class MeshRenderer {
  public:
    MeshRenderer() = default;
    ~MeshRenderer();
    MeshRenderer(const MeshRenderer&) = delete;
    MeshRenderer& operator=(const MeshRenderer&) = delete;

    // Compiles the shaders; returns an empty string or the compile log.
    std::string init();
    // Uploads the triangles (36 bytes per triangle) and their smooth normals (36 more).
    void upload(const Scene& scene);
    void draw(const glm::mat4& view, const glm::mat4& projection, bool wireframe, bool smooth = false) const;
    size_t triangle_count() const { return triangles_; }
    // Counts uploads: a cached image of the mesh is stale once it changes.
    uint64_t generation() const { return generation_; }

  private:
    ShaderProgram program_;
    unsigned vao_ = 0, vbo_ = 0, normal_vbo_ = 0;
    size_t triangles_ = 0;
    uint64_t generation_ = 0;
};

}  // namespace accelscope
