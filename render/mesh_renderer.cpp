#include "render/mesh_renderer.h"

#include "render/gl.h"
#include "render/shaders/mesh_frag.glsl.h"
#include "render/shaders/mesh_vert.glsl.h"

#include <glm/gtc/type_ptr.hpp>

namespace accelscope {

static_assert(sizeof(Triangle) == 9 * sizeof(float), "triangles are uploaded as they lie in memory");

MeshRenderer::~MeshRenderer() {
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

std::string MeshRenderer::init() {
    if (std::string err = program_.build("mesh", shaders::k_mesh_vert, shaders::k_mesh_frag); !err.empty())
        return err;
    glCreateVertexArrays(1, &vao_);
    glCreateBuffers(1, &vbo_);
    glVertexArrayVertexBuffer(vao_, 0, vbo_, 0, sizeof(glm::vec3));
    glEnableVertexArrayAttrib(vao_, 0);
    glVertexArrayAttribFormat(vao_, 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao_, 0, 0);
    return {};
}

void MeshRenderer::upload(const Scene& scene) {
    triangles_ = scene.size();
    // glNamedBufferData rather than immutable storage: a new scene re-specifies the same buffer.
    glNamedBufferData(vbo_, GLsizeiptr(triangles_ * sizeof(Triangle)),
                      triangles_ ? scene.triangles.data() : nullptr, GL_STATIC_DRAW);
}

void MeshRenderer::draw(const glm::mat4& view, const glm::mat4& projection, bool wireframe) const {
    if (triangles_ == 0) return;
    program_.use();
    glUniformMatrix4fv(program_.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(program_.uniform("u_proj"), 1, GL_FALSE, glm::value_ptr(projection));
    glUniform3f(program_.uniform("u_base_color"), 0.82f, 0.80f, 0.76f);
    glUniform3f(program_.uniform("u_wire_color"), 0.10f, 0.10f, 0.12f);
    glUniform1i(program_.uniform("u_wire"), 0);
    glBindVertexArray(vao_);
    if (wireframe) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
    }
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(triangles_ * 3));
    if (wireframe) {
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glUniform1i(program_.uniform("u_wire"), 1);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(triangles_ * 3));
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    glBindVertexArray(0);
}

}  // namespace accelscope
