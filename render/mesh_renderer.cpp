#include "render/mesh_renderer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <glm/gtc/type_ptr.hpp>

#include "core/scene/mesh_lod.h"
#include "render/gl.h"
#include "render/shaders/mesh_frag.glsl.h"
#include "render/shaders/mesh_vert.glsl.h"

namespace accelscope {

static_assert(sizeof(Triangle) == 9 * sizeof(float),
              "triangles are uploaded as they lie in memory");

std::vector<glm::vec3> smooth_normals(std::span<const Triangle> tris) {
    const size_t corners = tris.size() * 3;
    // Corners sorted by their position's bits: equal positions become runs.
    struct Key {
        std::array<uint32_t, 3> bits;
        uint32_t corner;
    };
    std::vector<Key> keys(corners);
    std::vector<glm::vec3> face(tris.size());
    for (size_t t = 0; t < tris.size(); ++t) {
        const Triangle& tri = tris[t];
        face[t] =
            glm::cross(tri.v1 - tri.v0, tri.v2 - tri.v0);  // length = 2 x area: area weighting
        const glm::vec3* v = &tri.v0;
        for (size_t k = 0; k < 3; ++k) {
            // +0.0f turns -0 into +0 so both spellings of zero share a vertex.
            const glm::vec3 p = v[k] + 0.0f;
            keys[t * 3 + k] = Key{{std::bit_cast<uint32_t>(p.x), std::bit_cast<uint32_t>(p.y),
                                   std::bit_cast<uint32_t>(p.z)},
                                  uint32_t(t * 3 + k)};
        }
    }
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.bits < b.bits; });
    std::vector<glm::vec3> normals(corners);
    for (size_t i = 0; i < corners;) {
        size_t j = i;
        glm::vec3 sum(0.0f);
        for (; j < corners && keys[j].bits == keys[i].bits; ++j) sum += face[keys[j].corner / 3];
        const float len = glm::length(sum);
        for (size_t k = i; k < j; ++k) {
            const glm::vec3 own = face[keys[k].corner / 3];
            const float own_len = glm::length(own);
            normals[keys[k].corner] =
                len > 0.0f ? sum / len : (own_len > 0.0f ? own / own_len : glm::vec3(0, 0, 1));
        }
        i = j;
    }
    return normals;
}

MeshRenderer::~MeshRenderer() {
    destroy(full_);
    destroy(lod_);
}

void MeshRenderer::destroy(Buffers& b) {
    if (b.normal_vbo) glDeleteBuffers(1, &b.normal_vbo);
    if (b.vbo) glDeleteBuffers(1, &b.vbo);
    if (b.vao) glDeleteVertexArrays(1, &b.vao);
    b = Buffers{};
}

void MeshRenderer::create(Buffers& b) const {
    glCreateVertexArrays(1, &b.vao);
    glCreateBuffers(1, &b.vbo);
    glVertexArrayVertexBuffer(b.vao, 0, b.vbo, 0, sizeof(glm::vec3));
    glEnableVertexArrayAttrib(b.vao, 0);
    glVertexArrayAttribFormat(b.vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(b.vao, 0, 0);
    glCreateBuffers(1, &b.normal_vbo);
    glVertexArrayVertexBuffer(b.vao, 1, b.normal_vbo, 0, sizeof(glm::vec3));
    glEnableVertexArrayAttrib(b.vao, 1);
    glVertexArrayAttribFormat(b.vao, 1, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(b.vao, 1, 1);
}

void MeshRenderer::fill(Buffers& b, std::span<const Triangle> tris) {
    b.triangles = tris.size();
    // glNamedBufferData rather than immutable storage: a new scene re-specifies the same buffer.
    glNamedBufferData(b.vbo, GLsizeiptr(tris.size_bytes()), tris.empty() ? nullptr : tris.data(),
                      GL_STATIC_DRAW);
    const std::vector<glm::vec3> normals = smooth_normals(tris);
    glNamedBufferData(b.normal_vbo, GLsizeiptr(normals.size() * sizeof(glm::vec3)),
                      normals.empty() ? nullptr : normals.data(), GL_STATIC_DRAW);
}

std::string MeshRenderer::init() {
    if (std::string err = program_.build("mesh", shaders::k_mesh_vert, shaders::k_mesh_frag);
        !err.empty())
        return err;
    create(full_);
    create(lod_);
    return {};
}

void MeshRenderer::upload(const Scene& scene, bool lod) {
    fill(full_, scene.triangles);
    fill(lod_, lod && scene.size() > kLodThreshold
                   ? simplify_to(scene.triangles, scene.bounds, kLodTriangles)
                   : std::vector<Triangle>{});
    ++generation_;
}

void MeshRenderer::draw(const glm::mat4& view, const glm::mat4& projection, bool wireframe,
                        bool smooth, bool lod) const {
    const Buffers& b = lod && has_lod() ? lod_ : full_;
    if (b.triangles == 0) return;
    program_.use();
    glUniformMatrix4fv(program_.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(program_.uniform("u_proj"), 1, GL_FALSE, glm::value_ptr(projection));
    glUniform3f(program_.uniform("u_base_color"), 0.82f, 0.80f, 0.76f);
    glUniform3f(program_.uniform("u_wire_color"), 0.10f, 0.10f, 0.12f);
    glUniform1i(program_.uniform("u_wire"), 0);
    glUniform1i(program_.uniform("u_smooth"), smooth ? 1 : 0);
    glUniform1f(program_.uniform("u_alpha"), 1.0f);
    glBindVertexArray(b.vao);
    if (wireframe) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
    }
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(b.triangles * 3));
    if (wireframe) {
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glUniform1i(program_.uniform("u_wire"), 1);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(b.triangles * 3));
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    glBindVertexArray(0);
}

void MeshRenderer::draw_range(const glm::mat4& view, const glm::mat4& projection, size_t first,
                              size_t count, const glm::vec3& color, float alpha,
                              bool smooth) const {
    first = std::min(first, full_.triangles);
    count = std::min(count, full_.triangles - first);
    if (count == 0) return;
    program_.use();
    glUniformMatrix4fv(program_.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(program_.uniform("u_proj"), 1, GL_FALSE, glm::value_ptr(projection));
    glUniform3f(program_.uniform("u_base_color"), color.r, color.g, color.b);
    glUniform1i(program_.uniform("u_wire"), 0);
    glUniform1i(program_.uniform("u_smooth"), smooth ? 1 : 0);
    glUniform1f(program_.uniform("u_alpha"), alpha);
    const bool ghost = alpha < 1.0f;
    if (ghost) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
    }
    glBindVertexArray(full_.vao);
    glDrawArrays(GL_TRIANGLES, GLint(first * 3), GLsizei(count * 3));
    glBindVertexArray(0);
    if (ghost) {
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }
}

}  // namespace accelscope
