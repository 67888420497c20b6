#include "core/render/text_overlay.h"

// Header-only; every function in it is static, so including it here keeps it private to this file.
#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace accelscope {

namespace {

// One axis-aligned glyph segment in font units (x right, y down, origin at the text's top-left).
struct Quad {
    float x0, y0, x1, y1;
};

// stb_easy_font writes 4 vertices of 16 bytes (x, y, z, rgba) per quad.
struct FontVertex {
    float x, y, z;
    unsigned char rgba[4];
};
static_assert(sizeof(FontVertex) == 16);

std::vector<Quad> layout(std::string_view text) {
    std::string copy(text);  // stb_easy_font_print takes a mutable char*
    // The header estimates ~270 bytes per character; a generous buffer means no truncation.
    std::vector<FontVertex> verts(text.size() * 32 + 64);
    const int n = stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, verts.data(),
                                      int(verts.size() * sizeof(FontVertex)));
    std::vector<Quad> quads(size_t(std::max(n, 0)));
    for (size_t q = 0; q < quads.size(); ++q) {
        const FontVertex* v = &verts[4 * q];
        Quad r{v[0].x, v[0].y, v[0].x, v[0].y};
        for (int k = 1; k < 4; ++k) {
            r.x0 = std::min(r.x0, v[k].x);
            r.y0 = std::min(r.y0, v[k].y);
            r.x1 = std::max(r.x1, v[k].x);
            r.y1 = std::max(r.y1, v[k].y);
        }
        quads[q] = r;
    }
    return quads;
}

void fill_rect(Image& image, int x0, int y0, int x1, int y1, Rgba8 color) {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, int(image.width));
    y1 = std::min(y1, int(image.height));
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) image.at(uint32_t(x), uint32_t(y)) = color;
}

}  // namespace

TextExtent text_extent(std::string_view text, int scale) {
    TextExtent e;
    for (const Quad& q : layout(text)) {
        e.width = std::max(e.width, int(std::lround(q.x1)));
        e.height = std::max(e.height, int(std::lround(q.y1)));
    }
    // A line without descenders still reserves their room, so labels of one row share a baseline.
    constexpr int kLineHeight = 9;  // cap height 7 + descender 2, in font units
    e.height = std::max(e.height, kLineHeight);
    return TextExtent{e.width * scale, e.height * scale};
}

void draw_text(Image& image, int x, int y, std::string_view text, Rgba8 color, int scale) {
    for (const Quad& q : layout(text)) {
        fill_rect(image, x + int(std::lround(q.x0 * float(scale))),
                  y + int(std::lround(q.y0 * float(scale))),
                  x + int(std::lround(q.x1 * float(scale))),
                  y + int(std::lround(q.y1 * float(scale))), color);
    }
}

void blend_rect(Image& image, int x0, int y0, int x1, int y1, Rgba8 color) {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, int(image.width));
    y1 = std::min(y1, int(image.height));
    const uint32_t a = color.a, ia = 255u - a;
    auto mix = [&](uint8_t src, uint8_t dst) {
        return uint8_t((src * a + dst * ia + 127u) / 255u);
    };
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            Rgba8& p = image.at(uint32_t(x), uint32_t(y));
            p = Rgba8{mix(color.r, p.r), mix(color.g, p.g), mix(color.b, p.b), p.a};
        }
    }
}

}  // namespace accelscope
