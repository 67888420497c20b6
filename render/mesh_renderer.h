#pragma once
// Rasterises the scene's triangle soup: flat or smooth shading with a headlight, optional wireframe
// drawn as a second pass (glPolygonMode lines over a polygon-offset fill, so lines win the depth
// test). Smooth shading reads per-vertex normals computed once at upload (smooth_normals).
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "render/shader_program.h"

namespace accelscope {

// One normal per triangle corner (3 per triangle, in triangle order): the area-weighted average of
// the face normals of all triangles with a corner at the same position (bit-exact), normalised; a
// corner whose average vanishes gets its own face's normal.
std::vector<glm::vec3> smooth_normals(std::span<const Triangle> tris);
inline std::vector<glm::vec3> smooth_normals(const Scene& scene) {
    return smooth_normals(scene.triangles);
}

class MeshRenderer {
  public:
    MeshRenderer() = default;
    ~MeshRenderer();
    MeshRenderer(const MeshRenderer&) = delete;
    MeshRenderer& operator=(const MeshRenderer&) = delete;

    // Compiles the shaders; returns an empty string or the compile log.
    std::string init();
    // Uploads the triangles (36 bytes per triangle) and their smooth normals (36 more). A mesh of
    // more than kLodThreshold triangles also gets its level of detail (mesh_lod.h: at most
    // kLodTriangles), which the view draws while the camera moves, unless `lod` is false.
    void upload(const Scene& scene, bool lod = true);
    // `lod`: draw the level of detail instead (when there is one).
    void draw(const glm::mat4& view, const glm::mat4& projection, bool wireframe,
              bool smooth = false, bool lod = false) const;
    // Triangles [first, first + count) of the full mesh in one colour; alpha < 1 draws them as a
    // ghost (blended, no depth writes, so whatever is drawn opaque before shows through). The
    // incremental build view draws the inserted triangles (uploaded in insertion order) opaque
    // and the rest ghosted.
    void draw_range(const glm::mat4& view, const glm::mat4& projection, size_t first, size_t count,
                    const glm::vec3& color, float alpha, bool smooth = false) const;
    size_t triangle_count() const { return full_.triangles; }
    bool has_lod() const { return lod_.triangles > 0; }
    size_t lod_triangle_count() const { return lod_.triangles; }

    static constexpr size_t kLodThreshold = 300000;
    static constexpr size_t kLodTriangles = 80000;
    // Counts uploads: a cached image of the mesh is stale once it changes.
    uint64_t generation() const { return generation_; }

  private:
    // One drawable triangle soup: positions and smooth normals, 3 vertices per triangle.
    struct Buffers {
        unsigned vao = 0, vbo = 0, normal_vbo = 0;
        size_t triangles = 0;
    };
    void create(Buffers& b) const;
    static void fill(Buffers& b, std::span<const Triangle> tris);
    static void destroy(Buffers& b);

    ShaderProgram program_;
    Buffers full_, lod_;
    uint64_t generation_ = 0;
};

}  // namespace accelscope
