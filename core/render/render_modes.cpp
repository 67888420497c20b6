#include "core/render/render_modes.h"

#include <array>

namespace accelscope {

namespace {
constexpr std::array kModes = {RenderMode::Shaded, RenderMode::Depth,    RenderMode::Normal,
                               RenderMode::PrimId, RenderMode::BoxTests, RenderMode::PrimTests};
}  // namespace

std::span<const RenderMode> render_modes() { return kModes; }

const char* render_mode_name(RenderMode m) {
    switch (m) {
        case RenderMode::Shaded:
            return "shaded";
        case RenderMode::Depth:
            return "depth";
        case RenderMode::Normal:
            return "normal";
        case RenderMode::PrimId:
            return "prim-id";
        case RenderMode::BoxTests:
            return "box-tests";
        case RenderMode::PrimTests:
            return "prim-tests";
    }
    return "?";
}

std::optional<RenderMode> parse_render_mode(std::string_view name) {
    for (RenderMode m : kModes)
        if (name == render_mode_name(m)) return m;
    return std::nullopt;
}

std::string render_mode_names() {
    std::string s;
    for (RenderMode m : kModes) {
        if (!s.empty()) s += ", ";
        s += render_mode_name(m);
    }
    return s;
}

bool is_heatmap(RenderMode m) { return m == RenderMode::BoxTests || m == RenderMode::PrimTests; }

const char* heatmap_label(RenderMode m) {
    switch (m) {
        case RenderMode::BoxTests:
            return "box tests / pixel";
        case RenderMode::PrimTests:
            return "prim tests / pixel";
        default:
            return "";
    }
}

}  // namespace accelscope
