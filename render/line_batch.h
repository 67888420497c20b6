#pragma once
// Coloured line segments in world space, one draw call, drawn over everything (no depth test):
// the traversal stepper's ray, its current [t_min, t_max] segment and the hit marker.
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/render/image.h"
#include "render/shader_program.h"

namespace accelscope {

class LineBatch {
  public:
    LineBatch() = default;
    ~LineBatch();
    LineBatch(const LineBatch&) = delete;
    LineBatch& operator=(const LineBatch&) = delete;

    std::string init();  // needs a current context

    void clear() { vertices_.clear(); }
    void add(const glm::vec3& a, const glm::vec3& b, Rgba8 color);
    // Three axis-aligned segments of half-length `size` crossing at p.
    void add_cross(const glm::vec3& p, float size, Rgba8 color);
    void upload();
    void draw(const glm::mat4& view_projection) const;
    size_t segments() const { return vertices_.size() / 2; }

  private:
    struct Vertex {
        glm::vec3 position;
        Rgba8 color;
    };
    ShaderProgram program_;
    unsigned vao_ = 0, vbo_ = 0;
    std::vector<Vertex> vertices_;
    size_t uploaded_ = 0;
};

}  // namespace accelscope
