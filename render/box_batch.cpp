#include "render/box_batch.h"

#include <algorithm>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl.h"
#include "render/shaders/box_frag.glsl.h"
#include "render/shaders/box_vert.glsl.h"

namespace accelscope {

namespace {
constexpr GLsizei kVerticesPerBox = 24;  // 12 edges
}  // namespace

BoxBatch::~BoxBatch() {
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

std::string BoxBatch::init() {
    if (std::string err = program_.build("box", shaders::k_box_vert, shaders::k_box_frag);
        !err.empty())
        return err;
    glCreateVertexArrays(1, &vao_);
    glCreateBuffers(1, &vbo_);
    glVertexArrayVertexBuffer(vao_, 0, vbo_, 0, sizeof(BoxInstance));
    glVertexArrayBindingDivisor(vao_, 0, 1);  // every attribute advances once per box
    const GLuint offsets[] = {offsetof(BoxInstance, bmin), offsetof(BoxInstance, bmax)};
    for (GLuint a = 0; a < 2; ++a) {
        glEnableVertexArrayAttrib(vao_, a);
        glVertexArrayAttribFormat(vao_, a, 3, GL_FLOAT, GL_FALSE, offsets[a]);
        glVertexArrayAttribBinding(vao_, a, 0);
    }
    glEnableVertexArrayAttrib(vao_, 2);
    glVertexArrayAttribFormat(vao_, 2, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(BoxInstance, color));
    glVertexArrayAttribBinding(vao_, 2, 0);
    return {};
}

void BoxBatch::upload(std::span<const BoxInstance> boxes) {
    count_ = boxes.size();
    glNamedBufferData(vbo_, GLsizeiptr(boxes.size_bytes()), boxes.empty() ? nullptr : boxes.data(),
                      GL_STATIC_DRAW);
}

void BoxBatch::draw(const glm::mat4& view_projection, bool depth_test, size_t max_count) const {
    const size_t count = std::min(count_, max_count);
    if (count == 0) return;
    program_.use();
    glUniformMatrix4fv(program_.uniform("u_view_proj"), 1, GL_FALSE,
                       glm::value_ptr(view_projection));
    glBindVertexArray(vao_);
    // Lines exactly on a mesh face should show, not flicker: LEQUAL against the mesh depth.
    if (depth_test)
        glDepthFunc(GL_LEQUAL);
    else
        glDisable(GL_DEPTH_TEST);
    glDrawArraysInstanced(GL_LINES, 0, kVerticesPerBox, GLsizei(count));
    if (depth_test)
        glDepthFunc(GL_LESS);
    else
        glEnable(GL_DEPTH_TEST);
    glBindVertexArray(0);
}

}  // namespace accelscope
