// Boxes panel: which node boxes the overlay draws and how they are coloured, with a legend. What
// the boxes are comes from the active structure's node table (a kd-tree's split planes and leaf
// voxels, a grid's non-empty cells always coloured by reference count).
#include <algorithm>
#include <cfloat>
#include <cmath>

#include "core/render/color_map.h"
#include "render/box_overlay.h"
#include "ui/imgui_include.h"
#include "ui/panels.h"
#include "ui/param_widgets.h"
#include "ui/range_slider.h"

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

// The log-scaled colour map of the SAH-cost / primitive-count modes, with its value range.
// `count_name`: what the count mode counts ("primitives", "references").
void draw_value_legend(BoxColorMode mode, const char* count_name, const BoxValueRange& r) {
    constexpr int kSteps = 64;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x, height = 14.0f;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (int i = 0; i < kSteps; ++i) {
        const float x0 = origin.x + width * float(i) / kSteps,
                    x1 = origin.x + width * float(i + 1) / kSteps;
        dl->AddRectFilled(ImVec2(x0, origin.y), ImVec2(x1, origin.y + height),
                          to_imgui(viridis((float(i) + 0.5f) / float(kSteps))));
    }
    ImGui::Dummy(ImVec2(width, height));
    const bool real = mode == BoxColorMode::SahCost || mode == BoxColorMode::EpoShare;
    const char* what = mode == BoxColorMode::SahCost      ? "SAH term"
                       : mode == BoxColorMode::EpoShare   ? "EPO term"
                       : mode == BoxColorMode::Visits     ? "visits"
                       : mode == BoxColorMode::BuildPhase ? "1: one workgroup, 2: many"
                                                          : count_name;
    if (real)
        ImGui::Text("%.3g", r.lo);
    else
        ImGui::Text("%.0f", r.lo);
    ImGui::SameLine();
    ImGui::TextDisabled("%s (log)", what);
    ImGui::SameLine(std::max(0.0f, width - 60.0f));
    if (real)
        ImGui::Text("%.3g", r.hi);
    else
        ImGui::Text("%.0f", r.hi);
}

// The histogram of the colouring value over the depth range and the range filter under it.
void draw_value_filter(BoxSelection& s, const ViewStatus& status) {
    if (status.box_histogram.empty()) return;
    const BoxValueRange& r = status.box_histogram_range;
    ImGui::PlotHistogram("##values", status.box_histogram.data(), int(status.box_histogram.size()),
                         0, nullptr, 0.0f, FLT_MAX,
                         ImVec2(ImGui::GetContentRegionAvail().x, 48.0f));
    tooltip(
        "boxes of the depth range by value: the first bar counts zeros, the others are "
        "log-spaced from the smallest to the largest positive value");
    float lo = float(std::max(s.value_min, r.lo)), hi = float(std::min(s.value_max, r.hi));
    if (ImGui::DragFloatRange2("show values", &lo, &hi, float(r.hi - r.lo) / 200.0f, float(r.lo),
                               float(r.hi), "%.3g", "%.3g", ImGuiSliderFlags_Logarithmic)) {
        s.value_min = lo <= float(r.lo) ? 0.0 : double(lo);
        s.value_max = hi >= float(r.hi) ? INFINITY : double(hi);
    }
    tooltip("draw only the boxes whose value lies in this range (at either end: no limit)");
    if (s.value_min > 0.0 || std::isfinite(s.value_max)) {
        ImGui::SameLine();
        if (ImGui::SmallButton("all")) {
            s.value_min = 0.0;
            s.value_max = INFINITY;
        }
    }
}

}  // namespace

void draw_boxes_panel(ViewState& view, const ViewStatus& status, const NodeTable* nodes) {
    ImGui::Checkbox("show boxes", &view.view.show_boxes);
    const char* count_word = nodes ? nodes->count_word() : "primitives";
    if (nodes && nodes->overlay_note()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("%s", nodes->overlay_note());
        ImGui::PopTextWrapPos();
    }
    if (nodes && nodes->overlay_by_count()) {
        draw_value_legend(BoxColorMode::PrimCount, count_word, status.box_range);
        ImGui::Text("%llu cells drawn", static_cast<unsigned long long>(status.boxes_drawn));
        return;
    }
    BoxSelection& s = view.boxes;
    const uint32_t tree_depth = status.tree_depth;
    // The depth range: one slider with two handles (range_slider.h), so min <= max.
    int lo = int(std::min(s.depth_min, tree_depth));
    int hi = int(std::min(s.depth_max, tree_depth));
    if (range_slider_int("depth range", lo, hi, 0, int(tree_depth))) {
        s.depth_min = uint32_t(lo);
        s.depth_max = uint32_t(hi);
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("drag either handle: boxes from depth %d to %d (0 = root, deepest %u)",
                          lo, hi, tree_depth);
    ImGui::Checkbox("leaves only", &s.leaves_only);
    ImGui::Checkbox("only the selected subtree", &s.hide_unlit);
    tooltip("with a node selected: draw only its subtree (otherwise the rest is dimmed)");
    // Colour by one of the values, or one colour for all boxes.
    const char* current = s.color_by_depth ? box_color_mode_name(s.mode) : "one colour";
    if (ImGui::BeginCombo("colour by", current)) {
        for (BoxColorMode m :
             {BoxColorMode::Depth, BoxColorMode::SahCost, BoxColorMode::PrimCount,
              BoxColorMode::EpoShare, BoxColorMode::Visits, BoxColorMode::BuildPhase})
            if (ImGui::Selectable(box_color_mode_name(m), s.color_by_depth && s.mode == m)) {
                s.color_by_depth = true;
                s.mode = m;
                s.value_min = 0.0;  // another value: the old filter means nothing
                s.value_max = INFINITY;
            }
        if (ImGui::Selectable("one colour", !s.color_by_depth)) s.color_by_depth = false;
        ImGui::EndCombo();
    }
    if (!s.color_by_depth) ImGui::ColorEdit3("colour", &s.color.x);
    if (s.color_by_depth && s.mode == BoxColorMode::Depth) draw_depth_legend(s);
    const bool measured = (s.mode != BoxColorMode::EpoShare || status.epo_measured) &&
                          (s.mode != BoxColorMode::Visits || status.visits_measured) &&
                          (s.mode != BoxColorMode::BuildPhase || status.phase_known);
    if (s.color_by_depth && s.mode != BoxColorMode::Depth && !measured) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled(s.mode == BoxColorMode::BuildPhase
                                ? "only a tree built with gpu-sah (VBHH13's task pool) has "
                                  "build phases"
                            : s.mode == BoxColorMode::EpoShare && status.visits_measured
                                ? "EPO is a BVH metric: this structure has none"
                                : "not measured yet: open View > Cost lab, which measures the "
                                  "active structure");
        ImGui::PopTextWrapPos();
    } else if (s.color_by_depth && s.mode != BoxColorMode::Depth) {
        draw_value_legend(s.mode, count_word, status.box_range);
        draw_value_filter(s, status);
    }
    ImGui::Text("%llu boxes drawn", static_cast<unsigned long long>(status.boxes_drawn));
}

}  // namespace accelscope
