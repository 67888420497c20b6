#pragma once
// An Image as a texture drawn over the whole viewport, one texel per pixel when the sizes match
// (texelFetch, no filtering): how the explorer shows the CPU ray tracer's image.
#include <cstdint>
#include <string>

#include "core/render/image.h"
#include "render/shader_program.h"

namespace accelscope {

class ImageQuad {
  public:
    ImageQuad() = default;
    ~ImageQuad();
    ImageQuad(const ImageQuad&) = delete;
    ImageQuad& operator=(const ImageQuad&) = delete;

    std::string init();
    void upload(const Image& image);
    bool empty() const { return width_ == 0; }
    // Fills the bound framebuffer's (0, 0, width, height) with the image, y = 0 at the top.
    void draw(uint32_t width, uint32_t height) const;

  private:
    ShaderProgram program_;
    unsigned vao_ = 0, texture_ = 0;
    uint32_t width_ = 0, height_ = 0;
};

}  // namespace accelscope
