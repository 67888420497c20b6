#include "render/readback.h"

#include <algorithm>

#include "render/gl.h"

namespace accelscope {

Image read_framebuffer(uint32_t width, uint32_t height) {
    Image img(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, GLsizei(width), GLsizei(height), GL_RGBA, GL_UNSIGNED_BYTE,
                 img.pixels.data());
    // The window is opaque whatever blending left in the alpha channel: screenshots should be too.
    for (Rgba8& p : img.pixels) p.a = 255;
    for (uint32_t y = 0; y < height / 2; ++y)
        std::swap_ranges(img.pixels.begin() + ptrdiff_t(y) * width,
                         img.pixels.begin() + ptrdiff_t(y + 1) * width,
                         img.pixels.begin() + ptrdiff_t(height - 1 - y) * width);
    return img;
}

}  // namespace accelscope
