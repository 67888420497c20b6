#pragma once
// Rasterises the scene's triangle soup: flat shading with a headlight, optional wireframe drawn as
// a second pass (glPolygonMode lines over a polygon-offset fill, so lines win the depth test).
#include "core/scene/scene.h"
#include "render/shader_program.h"

#include <glm/glm.hpp>
#include <string>

namespace accelscope {

class MeshRenderer {
  public:
    MeshRenderer() = default;
    ~MeshRenderer();
    MeshRenderer(const MeshRenderer&) = delete;
    MeshRenderer& operator=(const MeshRenderer&) = delete;

    // Compiles the shaders; returns an empty string or the compile log.
    std::string init();
    // Uploads the triangles (positions only: 36 bytes per triangle).
    void upload(const Scene& scene);
    void draw(const glm::mat4& view, const glm::mat4& projection, bool wireframe) const;
    size_t triangle_count() const { return triangles_; }

  private:
    ShaderProgram program_;
    unsigned vao_ = 0, vbo_ = 0;
    size_t triangles_ = 0;
};

}  // namespace accelscope
