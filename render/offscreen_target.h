#pragma once
// A framebuffer object with an RGBA8 colour and a 24-bit depth attachment: what headless runs and
// tests render into (an EGL surfaceless context has no default framebuffer).
#include <cstdint>
#include <string>

namespace accelscope {

class OffscreenTarget {
  public:
    OffscreenTarget() = default;
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    // (Re)allocates the attachments; returns an empty string or what is wrong.
    std::string resize(uint32_t width, uint32_t height);
    void bind() const;  // as the draw and read framebuffer
    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }

  private:
    void release();
    unsigned fbo_ = 0, color_ = 0, depth_ = 0;
    uint32_t width_ = 0, height_ = 0;
};

}  // namespace accelscope
