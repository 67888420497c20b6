#pragma once
// Wire boxes drawn with ONE instanced draw call: each instance is a box and a colour, its 24 line
// vertices (12 edges) generated in the vertex shader. The BVH node overlay and the traversal
// stepper's highlighted nodes both draw through it.
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string>

#include "core/render/image.h"
#include "render/shader_program.h"

namespace accelscope {

// The per-instance attributes, as the vertex shader reads them (locations 0, 1, 2).
struct BoxInstance {
    glm::vec3 bmin;
    glm::vec3 bmax;
    Rgba8 color;
};
static_assert(sizeof(BoxInstance) == 28);

class BoxBatch {
  public:
    BoxBatch() = default;
    ~BoxBatch();
    BoxBatch(const BoxBatch&) = delete;
    BoxBatch& operator=(const BoxBatch&) = delete;

    std::string init();  // needs a current context
    void upload(std::span<const BoxInstance> boxes);
    // `depth_test` off: the boxes show through the mesh (the stepper's highlights). At most
    // `max_count` instances (the first ones uploaded).
    void draw(const glm::mat4& view_projection, bool depth_test = true,
              size_t max_count = ~size_t(0)) const;
    size_t size() const { return count_; }

  private:
    ShaderProgram program_;
    unsigned vao_ = 0, vbo_ = 0;
    size_t count_ = 0;
};

}  // namespace accelscope
