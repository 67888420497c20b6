#pragma once
// Text and boxes drawn into an Image on the CPU, for labels that must be part of the image itself
// (heatmap legends in PNGs written by `accelscope render`, screenshots). The glyphs are
// stb_easy_font's segment font, scaled by an integer so strokes stay crisp.
#include <string_view>

#include "core/render/image.h"

namespace accelscope {

struct TextExtent {
    int width = 0, height = 0;  // pixels covered by the glyphs at the given scale
};

// Size of `text` (single or multi-line) drawn at `scale` (>= 1). The height covers descenders.
TextExtent text_extent(std::string_view text, int scale = 1);

// Draws `text` with its top-left corner at (x, y); pixels outside the image are clipped.
void draw_text(Image& image, int x, int y, std::string_view text, Rgba8 color, int scale = 1);

// Blends color (its alpha is the opacity) over the pixels [x0, x1) x [y0, y1), clipped.
void blend_rect(Image& image, int x0, int y0, int x1, int y1, Rgba8 color);

}  // namespace accelscope
