#pragma once
// What a render shows per pixel. The same names are used by `accelscope render --mode`, the GUI's
// renderer toggle and JSON reports.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace accelscope {

enum class RenderMode {
    Shaded,     // headlight Lambert, tinted per mesh
    Depth,      // hit distance, near (light) .. far (dark) over the image
    Normal,     // geometric normal facing the camera, * 0.5 + 0.5
    PrimId,     // a hash colour per triangle
    BoxTests,   // heatmap of ray/box tests per pixel (CountingObserver)
    PrimTests,  // heatmap of ray/triangle tests per pixel (CountingObserver)
};

// Every mode, in the order of the enum (for help texts, menus and tests).
std::span<const RenderMode> render_modes();
const char* render_mode_name(RenderMode m);
std::optional<RenderMode> parse_render_mode(std::string_view name);
// All mode names, comma-separated, for help texts and error messages.
std::string render_mode_names();
// Heatmap modes trace with a CountingObserver and show counts through the colour map.
bool is_heatmap(RenderMode m);
// The legend label of a heatmap mode ("box tests / pixel"); empty for the other modes.
const char* heatmap_label(RenderMode m);

}  // namespace accelscope
