// Boxes panel: which node boxes the overlay draws and how they are coloured, with a legend.
#include "render/box_overlay.h"
#include "ui/imgui_include.h"
#include "ui/panels.h"

#include <algorithm>

namespace accelscope {

namespace {

ImU32 to_imgui(Rgba8 c) { return IM_COL32(c.r, c.g, c.b, c.a); }

// The colour map over the selected depth range, with the end depths written under it.
void draw_depth_legend(const BoxSelection& s) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x, height = 14.0f;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const uint32_t levels = s.depth_max - s.depth_min + 1;
    for (uint32_t i = 0; i < levels; ++i) {
        const float x0 = origin.x + width * float(i) / float(levels);
        const float x1 = origin.x + width * float(i + 1) / float(levels);
        dl->AddRectFilled(ImVec2(x0, origin.y), ImVec2(x1, origin.y + height),
                          to_imgui(box_color(s, s.depth_min + i)));
    }
    ImGui::Dummy(ImVec2(width, height));
    ImGui::Text("depth %u", s.depth_min);
    ImGui::SameLine(std::max(0.0f, width - 60.0f));
    ImGui::Text("depth %u", s.depth_max);
}

}  // namespace

void draw_boxes_panel(ExplorerState& state) {
    if (!ImGui::Begin("Boxes")) {
        ImGui::End();
        return;
    }
    ImGui::Checkbox("show boxes", &state.view.show_boxes);
    BoxSelection& s = state.boxes;
    // The two handles of the depth range: each slider is bounded by the other, so min <= max.
    const int deepest = int(state.tree_depth);
    int lo = int(std::min(s.depth_min, state.tree_depth));
    int hi = int(std::min(s.depth_max, state.tree_depth));
    if (ImGui::SliderInt("min depth", &lo, 0, std::max(hi, 0), "%d", ImGuiSliderFlags_AlwaysClamp))
        s.depth_min = uint32_t(lo);
    if (ImGui::SliderInt("max depth", &hi, lo, std::max(deepest, lo), "%d", ImGuiSliderFlags_AlwaysClamp))
        s.depth_max = uint32_t(hi);
    ImGui::Checkbox("leaves only", &s.leaves_only);
    ImGui::Checkbox("colour by depth", &s.color_by_depth);
    if (!s.color_by_depth) ImGui::ColorEdit3("colour", &s.color.x);
    if (s.color_by_depth) draw_depth_legend(s);
    ImGui::Text("%llu boxes drawn", static_cast<unsigned long long>(state.boxes_drawn));
    ImGui::End();
}

}  // namespace accelscope
