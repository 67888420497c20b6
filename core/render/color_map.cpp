#include "core/render/color_map.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace accelscope {

namespace {

// Viridis at x = 0, 1/8, ..., 1. The map is smooth enough that linear interpolation between nine
// stops stays visually indistinguishable from the 256-entry table.
constexpr std::array<std::array<uint8_t, 3>, 9> kViridis = {{
    {68, 1, 84},
    {71, 45, 123},
    {59, 82, 139},
    {44, 114, 142},
    {33, 144, 140},
    {39, 173, 129},
    {93, 200, 99},
    {170, 220, 50},
    {253, 231, 37},
}};

// PCG output permutation (O'Neill 2014): cheap and without visible patterns in consecutive ids.
uint32_t pcg_hash(uint32_t v) {
    const uint32_t state = v * 747796405u + 2891336453u;
    const uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

}  // namespace

Rgba8 viridis(float x) {
    if (!(x > 0.0f)) x = 0.0f;  // also maps NaN to the bottom of the scale
    x = std::min(x, 1.0f);
    const float f = x * float(kViridis.size() - 1);
    const size_t i = std::min(size_t(f), kViridis.size() - 2);
    const float w = f - float(i);
    Rgba8 c;
    uint8_t* out[3] = {&c.r, &c.g, &c.b};
    for (int k = 0; k < 3; ++k) {
        const float v = (1.0f - w) * kViridis[i][k] + w * kViridis[i + 1][k];
        *out[k] = uint8_t(std::lround(v));
    }
    return c;
}

Rgba8 hash_color(uint32_t id) {
    const uint32_t h = pcg_hash(id);
    // Channels in [64, 255]: no id is drawn near-black, which would read as background.
    return Rgba8{uint8_t(64 + (h & 0xffu) * 191 / 255),
                 uint8_t(64 + ((h >> 8) & 0xffu) * 191 / 255),
                 uint8_t(64 + ((h >> 16) & 0xffu) * 191 / 255), 255};
}

}  // namespace accelscope
