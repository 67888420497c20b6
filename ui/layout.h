#pragma once
// The explorer's window layout: panels docked into a left column, a right column and a bottom
// strip across the window (ImGui 1.86 has no docking branch: fixed regions that follow the
// window size, each foldable and resized by a splitter), and the 3D view in the rectangle that
// remains. Tab hides every panel; the layout persists with the other settings.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

namespace accelscope {

enum class PanelId : uint8_t {
    Structure,
    Boxes,
    View,
    Statistics,
    Structures,
    Messages,
    Tree,
    NodeInspector,
    Stepper,
    Replay,
    Hybrid,
    FileBrowser,
    CostLab,
    Diagram,
};
inline constexpr size_t kPanelCount = 14;

enum class Region : uint8_t { Left, Right, Bottom, Window };  // Window: a floating window

struct PanelInfo {
    PanelId id;
    const char* title;  // the header, the View menu's entry and the settings' key
    Region region;
    bool open_by_default;
    float min_region_size = 0.0f;  // while open, its column is at least this wide (bottom: tall)
    float bottom_weight = 1.0f;    // its share of the bottom strip's width
};
std::span<const PanelInfo> panel_infos();
const PanelInfo& panel_info(PanelId p);

struct LayoutState {
    std::array<bool, kPanelCount> open = default_open();
    float left = 290.0f, right = 290.0f, bottom = 190.0f;  // region sizes in pixels
    bool left_folded = false, right_folded = false;
    // Unset: folded when the window is less than kTallWindow pixels high, so the 3D view keeps
    // at least half of a 1280 x 800 window.
    std::optional<bool> bottom_folded;
    bool hidden = false;  // Tab: no panels, no menu bar; the whole window is the view

    static constexpr float kFoldedSize = 22.0f;
    static constexpr float kSplitter = 6.0f;
    static constexpr float kMinColumn = 160.0f, kMinBottom = 60.0f;
    static constexpr float kTallWindow = 1000.0f;

    bool is_open(PanelId p) const { return open[size_t(p)]; }
    void set_open(PanelId p, bool on) { open[size_t(p)] = on; }
    static std::array<bool, kPanelCount> default_open();
};

// The 3D view's rectangle in framebuffer pixels, y = 0 at the top.
struct ViewRect {
    uint32_t x = 0, y = 0, width = 0, height = 0;
    bool contains(float px, float py) const {
        return px >= float(x) && py >= float(y) && px < float(x + width) && py < float(y + height);
    }
};

// The regions of a width x height window under `state` (menu_height: the main menu bar's),
// without drawing anything: what draw_layout places, and the view it leaves.
struct LayoutRects {
    float top = 0.0f;                                // below the menu bar
    float left = 0.0f, right = 0.0f, bottom = 0.0f;  // region extents (folded: kFoldedSize)
    bool bottom_folded = false;
    ViewRect view;
};
LayoutRects layout_rects(const LayoutState& state, float width, float height, float menu_height);

// Draws the regions and their open panels (`panel` draws a panel's contents), the splitters and
// the fold buttons; `bottom_summary` is shown in the folded bottom strip. Returns the view.
// Call between ImGui::NewFrame and Render, after the main menu bar.
ViewRect draw_layout(LayoutState& state, float menu_height,
                     const std::function<void(PanelId)>& panel, const std::string& bottom_summary);

}  // namespace accelscope
