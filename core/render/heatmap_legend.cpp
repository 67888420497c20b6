#include "core/render/heatmap_legend.h"

#include <algorithm>
#include <string>

#include "core/render/color_map.h"
#include "core/render/text_overlay.h"

namespace accelscope {

bool draw_heatmap_legend(Image& image, uint32_t scale_max, std::string_view label, bool clamped) {
    // Font units are ~6 px per glyph: double them from 640 px on so the text stays legible
    // when the image is viewed scaled down.
    const int s = (image.width >= 640 && image.height >= 400) ? 2 : 1;
    const int pad = 4 * s, margin = 6 * s, gap = 3 * s;
    const std::string max_text = std::to_string(scale_max) + (clamped ? "+" : "");
    const TextExtent label_e = text_extent(label, s);
    const TextExtent zero_e = text_extent("0", s);
    const TextExtent max_e = text_extent(max_text, s);
    const int bar_w = std::max({label_e.width, zero_e.width + max_e.width + 4 * s, 100 * s});
    const int bar_h = 10 * s;
    const int box_w = bar_w + 2 * pad;
    const int box_h = pad + label_e.height + gap + bar_h + gap + zero_e.height + pad;
    const int box_x = int(image.width) - margin - box_w;
    const int box_y = int(image.height) - margin - box_h;
    if (box_x < 0 || box_y < 0) return false;

    const Rgba8 white{255, 255, 255, 255};
    blend_rect(image, box_x, box_y, box_x + box_w, box_y + box_h, Rgba8{12, 12, 12, 215});
    const int x = box_x + pad;
    int y = box_y + pad;
    draw_text(image, x, y, label, white, s);
    y += label_e.height + gap;
    // A 1-pixel light frame separates the dark end of the bar from the dark backing.
    blend_rect(image, x - 1, y - 1, x + bar_w + 1, y + bar_h + 1, Rgba8{200, 200, 200, 255});
    for (int i = 0; i < bar_w; ++i) {
        const Rgba8 c = viridis(bar_w > 1 ? float(i) / float(bar_w - 1) : 0.0f);
        blend_rect(image, x + i, y, x + i + 1, y + bar_h, c);
    }
    y += bar_h + gap;
    draw_text(image, x, y, "0", white, s);
    draw_text(image, x + bar_w - max_e.width, y, max_text, white, s);
    return true;
}

}  // namespace accelscope
