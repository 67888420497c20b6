#include "render/line_batch.h"

#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl.h"
#include "render/shaders/box_frag.glsl.h"
#include "render/shaders/line_vert.glsl.h"

namespace accelscope {

LineBatch::~LineBatch() {
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

std::string LineBatch::init() {
    // The box program's fragment shader passes the colour through: shared.
    if (std::string err = program_.build("line", shaders::k_line_vert, shaders::k_box_frag);
        !err.empty())
        return err;
    glCreateVertexArrays(1, &vao_);
    glCreateBuffers(1, &vbo_);
    glVertexArrayVertexBuffer(vao_, 0, vbo_, 0, sizeof(Vertex));
    glEnableVertexArrayAttrib(vao_, 0);
    glVertexArrayAttribFormat(vao_, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
    glVertexArrayAttribBinding(vao_, 0, 0);
    glEnableVertexArrayAttrib(vao_, 1);
    glVertexArrayAttribFormat(vao_, 1, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex, color));
    glVertexArrayAttribBinding(vao_, 1, 0);
    return {};
}

void LineBatch::add(const glm::vec3& a, const glm::vec3& b, Rgba8 color) {
    vertices_.push_back({a, color});
    vertices_.push_back({b, color});
}

void LineBatch::add_cross(const glm::vec3& p, float size, Rgba8 color) {
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec3 d(0.0f);
        d[axis] = size;
        add(p - d, p + d, color);
    }
}

void LineBatch::upload() {
    uploaded_ = vertices_.size();
    glNamedBufferData(vbo_, GLsizeiptr(vertices_.size() * sizeof(Vertex)),
                      vertices_.empty() ? nullptr : vertices_.data(), GL_DYNAMIC_DRAW);
}

void LineBatch::draw(const glm::mat4& view_projection) const {
    if (uploaded_ == 0) return;
    program_.use();
    glUniformMatrix4fv(program_.uniform("u_view_proj"), 1, GL_FALSE,
                       glm::value_ptr(view_projection));
    glBindVertexArray(vao_);
    glDisable(GL_DEPTH_TEST);
    // Width 1: wide lines are an error in forward-compatible core contexts; colour carries meaning.
    glDrawArrays(GL_LINES, 0, GLsizei(uploaded_));
    glEnable(GL_DEPTH_TEST);
    glBindVertexArray(0);
}

}  // namespace accelscope
