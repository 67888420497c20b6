#include "render/image_quad.h"

#include "render/gl.h"
#include "render/shaders/image_frag.glsl.h"
#include "render/shaders/image_vert.glsl.h"

namespace accelscope {

ImageQuad::~ImageQuad() {
    if (texture_) glDeleteTextures(1, &texture_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

std::string ImageQuad::init() {
    if (std::string err = program_.build("image", shaders::k_image_vert, shaders::k_image_frag);
        !err.empty())
        return err;
    glCreateVertexArrays(1,
                         &vao_);  // core profile: a draw needs a bound VAO, even without attributes
    return {};
}

void ImageQuad::upload(const Image& image) {
    if (image.empty()) return;
    if (image.width != width_ || image.height != height_) {
        if (texture_) glDeleteTextures(1, &texture_);
        glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
        glTextureStorage2D(texture_, 1, GL_RGBA8, GLsizei(image.width), GLsizei(image.height));
        glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        width_ = image.width;
        height_ = image.height;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTextureSubImage2D(texture_, 0, 0, 0, GLsizei(width_), GLsizei(height_), GL_RGBA,
                        GL_UNSIGNED_BYTE, image.data());
}

void ImageQuad::draw(uint32_t width, uint32_t height) const {
    if (empty() || width == 0 || height == 0) return;
    glViewport(0, 0, GLsizei(width), GLsizei(height));
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    program_.use();
    glUniform1i(program_.uniform("u_image"), 0);
    glUniform2f(program_.uniform("u_viewport"), float(width), float(height));
    glBindTextureUnit(0, texture_);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

}  // namespace accelscope
