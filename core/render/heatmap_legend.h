#pragma once
// The colour bar of a heatmap image with its scale printed beside it, so a PNG can be read
// without knowing which numbers produced it.
#include <cstdint>
#include <string_view>

#include "core/render/image.h"

namespace accelscope {

// Draws, in the bottom-right corner on a dark backing box: `label` (e.g. "box tests / pixel"),
// the viridis bar from 0 to scale_max, "0" under its left end and scale_max under its right end
// ("+" appended when `clamped`, i.e. some pixels exceed the scale). Text is white; the glyph size
// grows with the image. Returns false and draws nothing when the image is too small to hold it.
bool draw_heatmap_legend(Image& image, uint32_t scale_max, std::string_view label, bool clamped);

}  // namespace accelscope
