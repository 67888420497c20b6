#include "ui/panels.h"

#include "ui/imgui_include.h"

#include <algorithm>

namespace accelscope {

void draw_panels(ExplorerState& state) {
    // Structure and boxes on the left, statistics and view on the right, placed once; the user may move the panels afterwards.
    constexpr float kWidth = 330.0f;
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(kWidth, 0), ImGuiCond_FirstUseEver);
    draw_structure_panel(state);
    ImGui::SetNextWindowPos(ImVec2(10, 290), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(kWidth, 0), ImGuiCond_FirstUseEver);
    draw_boxes_panel(state);
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 290, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(280, 0), ImGuiCond_FirstUseEver);
    draw_statistics_panel(state);
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 290, 250), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(280, 0), ImGuiCond_FirstUseEver);
    draw_view_panel(state);
    // Structures and messages along the bottom; in a small window they start collapsed there, so
    // they do not cover the 3D view.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const bool small = display.y < 600.0f;
    const float bottom_y = small ? display.y - 25.0f : display.y - 200.0f;
    ImGui::SetNextWindowPos(ImVec2(10, bottom_y), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(660, 190), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(small, ImGuiCond_FirstUseEver);
    draw_structures_panel(state);
    ImGui::SetNextWindowPos(ImVec2(680, bottom_y), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(std::max(display.x - 690.0f, 300.0f), 190), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(small, ImGuiCond_FirstUseEver);
    draw_messages_panel(state);
    // Tree view and node inspector side by side at the top, between the two columns.
    ImGui::SetNextWindowPos(ImVec2(350, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(290, 250), ImGuiCond_FirstUseEver);
    draw_tree_panel(state);
    ImGui::SetNextWindowPos(ImVec2(650, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330, 340), ImGuiCond_FirstUseEver);
    draw_node_inspector_panel(state);
}

}  // namespace accelscope
