#include "ui/panels.h"

#include <algorithm>
#include <optional>

#include "ui/imgui_include.h"

namespace accelscope {

const std::array<const char*, kPanelCount>& panel_names() {
    static const std::array<const char*, kPanelCount> names = {
        "Structure", "Boxes",          "View",    "Statistics", "Structures", "Messages",
        "Tree",      "Node inspector", "Stepper", "Replay",     "Hybrid",     "Open scene"};
    return names;
}

void draw_panels(ExplorerState& state) {
    draw_menu_bar(state);
    // Structure and boxes on the left, statistics and view on the right, placed once; the user
    // may move the panels afterwards. A hidden panel (View menu) is not begun at all.
    constexpr float kWidth = 330.0f;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const auto place = [&](size_t panel, ImVec2 pos, ImVec2 size,
                           std::optional<bool> collapsed = {}) {
        if (!state.panel_open[panel]) return false;
        ImGui::SetNextWindowPos(pos, ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSize(size, ImGuiCond_FirstUseEver);
        if (collapsed) ImGui::SetNextWindowCollapsed(*collapsed, ImGuiCond_FirstUseEver);
        return true;
    };
    if (place(0, ImVec2(10, 30), ImVec2(kWidth, 0))) draw_structure_panel(state);
    // Tall enough for the kd-tree rows (split-plane note, legend) without scrolling.
    if (place(1, ImVec2(10, 315), ImVec2(kWidth, 240))) draw_boxes_panel(state);
    if (place(3, ImVec2(display.x - 290, 30), ImVec2(280, 0))) draw_statistics_panel(state);
    // Tall enough for the ray-traced rows (mode, colour bar) switched on later.
    if (place(2, ImVec2(display.x - 290, 250), ImVec2(280, 310))) draw_view_panel(state);
    // Structures and messages along the bottom; in a small window they start collapsed there, so
    // they do not cover the 3D view.
    const bool small = display.y < 600.0f;
    const float bottom_y = small ? display.y - 25.0f : display.y - 200.0f;
    // The comparison table of a BVH, a kd-tree and a grid needs ~800 px
    // (tests/ui/test_structures_table.cpp); the log keeps at least 300.
    const float structures_w = std::clamp(display.x - 460.0f, 560.0f, 820.0f);
    if (place(kStructuresPanel, ImVec2(10, bottom_y), ImVec2(structures_w, 190), small))
        draw_structures_panel(state);
    if (place(5, ImVec2(structures_w + 20.0f, bottom_y),
              ImVec2(std::max(display.x - structures_w - 30.0f, 300.0f), 190), small))
        draw_messages_panel(state);
    // Tree view and node inspector side by side at the top, between the two columns.
    if (place(6, ImVec2(350, 30), ImVec2(290, 250))) draw_tree_panel(state);
    if (place(7, ImVec2(650, 30), ImVec2(330, 340))) draw_node_inspector_panel(state);
    // The stepper (closed at first: View > Stepper, or `view --stepper-pixel`) over the right
    // column.
    if (place(kStepperPanel, ImVec2(std::max(350.0f, display.x - 490.0f), 30),
              ImVec2(480, std::max(300.0f, display.y - 40.0f))))
        draw_stepper_panel(state);
    // The optimisation replay (closed at first: View > Replay, or `view --replay`), also on the
    // right.
    if (place(kReplayPanel, ImVec2(std::max(350.0f, display.x - 490.0f), 30),
              ImVec2(480, std::max(300.0f, display.y - 40.0f))))
        draw_replay_panel(state);
    // The hybrid decision (closed at first: View > Hybrid, or `view --hybrid R`) in the middle.
    if (place(kHybridPanel, ImVec2(350, 30), ImVec2(520, 540))) draw_hybrid_panel(state);
    // The file browser (File > Open...) last, over the others.
    if (place(kFileBrowserPanel, ImVec2(350, 60), ImVec2(520, 420))) draw_file_browser_panel(state);
}

}  // namespace accelscope
