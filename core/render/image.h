#pragma once
// An 8-bit RGBA image, row-major with y = 0 at the top (the camera's pixel convention), so a
// renderer writes pixel (x, y) of Camera::primary_ray(x, y) to at(x, y) and a PNG writer or a
// GL texture upload takes data() as it is.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace accelscope {

struct Rgba8 {
    uint8_t r = 0, g = 0, b = 0, a = 255;
    friend bool operator==(const Rgba8&, const Rgba8&) = default;
};
static_assert(sizeof(Rgba8) == 4, "Rgba8 must be tightly packed (PNG rows, GL uploads)");

struct Image {
    uint32_t width = 0, height = 0;
    std::vector<Rgba8> pixels;  // width * height

    Image() = default;
    Image(uint32_t w, uint32_t h, Rgba8 fill = {})
        : width(w), height(h), pixels(size_t(w) * h, fill) {}

    bool empty() const { return pixels.empty(); }
    bool contains(int x, int y) const {
        return x >= 0 && y >= 0 && uint32_t(x) < width && uint32_t(y) < height;
    }
    Rgba8& at(uint32_t x, uint32_t y) { return pixels[size_t(y) * width + x]; }
    const Rgba8& at(uint32_t x, uint32_t y) const { return pixels[size_t(y) * width + x]; }
    // Tightly packed RGBA bytes, stride width * 4.
    const uint8_t* data() const { return reinterpret_cast<const uint8_t*>(pixels.data()); }
};

}  // namespace accelscope
