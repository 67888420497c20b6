#include "ui/layout.h"

#include <algorithm>
#include <vector>

#include "ui/imgui_include.h"

namespace accelscope {

namespace {

// In View-menu order (by id). The stepper, the replay, the hybrid decision and the cost lab
// need a wider column.
constexpr PanelInfo kPanels[] = {
    {PanelId::Structure, "Structure", Region::Left, true},
    {PanelId::Boxes, "Boxes", Region::Left, true},
    {PanelId::View, "View", Region::Left, true},
    {PanelId::Statistics, "Statistics", Region::Right, true},
    {PanelId::Structures, "Structures", Region::Bottom, true, 0.0f, 3.0f},
    {PanelId::Messages, "Messages", Region::Bottom, true, 0.0f, 1.0f},
    {PanelId::Tree, "Tree", Region::Right, true},
    {PanelId::NodeInspector, "Node inspector", Region::Right, true},
    {PanelId::Stepper, "Stepper", Region::Right, false, 440.0f},
    {PanelId::Replay, "Replay", Region::Right, false, 440.0f},
    {PanelId::Hybrid, "Hybrid", Region::Right, false, 440.0f},
    {PanelId::FileBrowser, "Open scene", Region::Window, false},
    {PanelId::CostLab, "Cost lab", Region::Right, false, 460.0f},
    {PanelId::Diagram, "Ray diagram", Region::Bottom, false, 340.0f, 4.0f},
};
static_assert(std::size(kPanels) == kPanelCount);

constexpr ImGuiWindowFlags kRegionFlags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                          ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoBringToFrontOnFocus;

float open_min_size(const LayoutState& s, Region r) {
    float m = 0.0f;
    for (const PanelInfo& p : kPanels)
        if (p.region == r && s.is_open(p.id)) m = std::max(m, p.min_region_size);
    return m;
}

bool any_open(const LayoutState& s, Region r) {
    for (const PanelInfo& p : kPanels)
        if (p.region == r && s.is_open(p.id)) return true;
    return false;
}

// A splitter bar: dragging it moves `size` by the mouse (sign: +1 grows to the right / down).
void splitter(const char* id, ImVec2 pos, ImVec2 size, bool vertical, float sign, float& value,
              float lo, float hi) {
    ImGui::SetNextWindowPos(pos);
    ImGui::SetNextWindowSize(size);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin(id, nullptr,
                 kRegionFlags | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoScrollbar);
    ImGui::InvisibleButton("##bar", size);
    if (ImGui::IsItemHovered() || ImGui::IsItemActive())
        ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
    if (ImGui::IsItemActive()) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        value = std::clamp(value + sign * (vertical ? d.x : d.y), lo, hi);
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

// The open panels of a column as collapsing sections, one under the other.
void draw_column(const char* id, Region region, ImVec2 pos, ImVec2 size, bool& folded,
                 const LayoutState& state, const std::function<void(PanelId)>& panel) {
    ImGui::SetNextWindowPos(pos);
    ImGui::SetNextWindowSize(size);
    ImGui::Begin(id, nullptr, kRegionFlags);
    if (folded) {
        if (ImGui::SmallButton(region == Region::Left ? ">" : "<")) folded = false;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("show the panels of this column");
        ImGui::End();
        return;
    }
    if (ImGui::SmallButton(region == Region::Left ? "<" : ">")) folded = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("fold this column (Tab hides every panel)");
    for (const PanelInfo& p : kPanels) {
        if (p.region != region || !state.is_open(p.id)) continue;
        ImGui::PushID(int(p.id));
        if (ImGui::CollapsingHeader(p.title, ImGuiTreeNodeFlags_DefaultOpen)) panel(p.id);
        ImGui::PopID();
    }
    ImGui::End();
}

// The open bottom panels side by side, in resizable table columns.
void draw_bottom(ImVec2 pos, ImVec2 size, bool& folded, const LayoutState& state,
                 const std::function<void(PanelId)>& panel, const std::string& summary) {
    ImGui::SetNextWindowPos(pos);
    ImGui::SetNextWindowSize(size);
    ImGui::Begin("##bottom", nullptr, kRegionFlags | ImGuiWindowFlags_NoScrollbar);
    std::vector<const PanelInfo*> shown;
    for (const PanelInfo& p : kPanels)
        if (p.region == Region::Bottom && state.is_open(p.id)) shown.push_back(&p);
    if (ImGui::SmallButton(folded ? "^" : "v")) folded = !folded;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip(folded ? "show the bottom strip" : "fold it");
    if (folded) {
        std::string titles;
        for (const PanelInfo* p : shown) {
            if (!titles.empty()) titles += " | ";
            titles += p->title;
        }
        ImGui::SameLine();
        ImGui::TextDisabled("%s", titles.c_str());
        if (!summary.empty()) {
            ImGui::SameLine();
            ImGui::TextUnformatted(summary.c_str());
        }
        ImGui::End();
        return;
    }
    if (!shown.empty() &&
        ImGui::BeginTable("##bottom_panels", int(shown.size()),
                          ImGuiTableFlags_Resizable | ImGuiTableFlags_BordersInnerV,
                          ImGui::GetContentRegionAvail())) {
        for (const PanelInfo* p : shown)
            ImGui::TableSetupColumn(p->title, ImGuiTableColumnFlags_WidthStretch, p->bottom_weight);
        ImGui::TableNextRow();
        for (const PanelInfo* p : shown) {
            ImGui::TableNextColumn();
            ImGui::TextDisabled("%s", p->title);
            ImGui::PushID(int(p->id));
            ImGui::BeginChild("##panel", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
            panel(p->id);
            ImGui::EndChild();
            ImGui::PopID();
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

}  // namespace

std::span<const PanelInfo> panel_infos() { return kPanels; }
const PanelInfo& panel_info(PanelId p) { return kPanels[size_t(p)]; }

std::array<bool, kPanelCount> LayoutState::default_open() {
    std::array<bool, kPanelCount> a{};
    for (const PanelInfo& p : kPanels) a[size_t(p.id)] = p.open_by_default;
    return a;
}

LayoutRects layout_rects(const LayoutState& s, float width, float height, float menu_height) {
    LayoutRects r;
    if (s.hidden) {
        r.view = {0, 0, uint32_t(std::max(width, 0.0f)), uint32_t(std::max(height, 0.0f))};
        return r;
    }
    r.top = menu_height;
    const float avail_h = std::max(0.0f, height - r.top);
    // The bottom strip across the window: folded to one line, or as set (leaving the view 80
    // pixels); none when no panel of it is open.
    r.bottom_folded = s.bottom_folded.value_or(height < LayoutState::kTallWindow);
    if (any_open(s, Region::Bottom))
        r.bottom = r.bottom_folded
                       ? LayoutState::kFoldedSize
                       : std::clamp(std::max(s.bottom, open_min_size(s, Region::Bottom)),
                                    LayoutState::kMinBottom,
                                    std::max(LayoutState::kMinBottom, avail_h - 80.0f));
    // Columns above it: as set, widened for the panels that need it, never more than leaves the
    // view 80 pixels; a column with no open panel takes no space.
    const auto column = [&](Region reg, float set, bool folded) {
        if (!any_open(s, reg)) return 0.0f;
        if (folded) return LayoutState::kFoldedSize;
        return std::max({set, open_min_size(s, reg), LayoutState::kMinColumn});
    };
    r.left = column(Region::Left, s.left, s.left_folded);
    r.right = column(Region::Right, s.right, s.right_folded);
    const float max_columns = std::max(0.0f, width - 80.0f);
    if (r.left + r.right > max_columns) {
        const float k = max_columns / (r.left + r.right);
        r.left *= k;
        r.right *= k;
    }
    const float vw = std::max(0.0f, width - r.left - r.right);
    const float vh = std::max(0.0f, avail_h - r.bottom);
    r.view = {uint32_t(r.left), uint32_t(r.top), uint32_t(vw), uint32_t(vh)};
    return r;
}

ViewRect draw_layout(LayoutState& s, float menu_height, const std::function<void(PanelId)>& panel,
                     const std::string& bottom_summary) {
    const ImGuiIO& io = ImGui::GetIO();
    const float w = io.DisplaySize.x, h = io.DisplaySize.y;
    const LayoutRects r = layout_rects(s, w, h, menu_height);
    if (!s.hidden) {
        const float col_h = h - r.top - r.bottom;
        if (r.left > 0.0f)
            draw_column("##left", Region::Left, ImVec2(0, r.top), ImVec2(r.left, col_h),
                        s.left_folded, s, panel);
        if (r.right > 0.0f)
            draw_column("##right", Region::Right, ImVec2(w - r.right, r.top),
                        ImVec2(r.right, col_h), s.right_folded, s, panel);
        if (r.bottom > 0.0f) {
            bool folded = r.bottom_folded;
            draw_bottom(ImVec2(0, h - r.bottom), ImVec2(w, r.bottom), folded, s, panel,
                        bottom_summary);
            if (folded != r.bottom_folded) s.bottom_folded = folded;
        }
        // Splitters on the inner edges of unfolded regions.
        const float half = LayoutState::kSplitter * 0.5f;
        const float max_col = std::max(LayoutState::kMinColumn, w * 0.6f);
        // (Dragged from the width shown, which may be wider than the one set.)
        if (r.left > 0.0f && !s.left_folded) {
            float v = r.left;
            splitter("##split_left", ImVec2(r.left - half, r.top),
                     ImVec2(LayoutState::kSplitter, col_h), true, 1.0f, v, LayoutState::kMinColumn,
                     max_col);
            if (v != r.left) s.left = v;
        }
        if (r.right > 0.0f && !s.right_folded) {
            float v = r.right;
            splitter("##split_right", ImVec2(w - r.right - half, r.top),
                     ImVec2(LayoutState::kSplitter, col_h), true, -1.0f, v, LayoutState::kMinColumn,
                     max_col);
            if (v != r.right) s.right = v;
        }
        if (r.bottom > 0.0f && !r.bottom_folded) {
            float v = r.bottom;
            splitter("##split_bottom", ImVec2(0, h - r.bottom - half),
                     ImVec2(w, LayoutState::kSplitter), false, -1.0f, v, LayoutState::kMinBottom,
                     std::max(LayoutState::kMinBottom, h * 0.7f));
            if (v != r.bottom) s.bottom = v;
        }
        // Floating panels.
        for (const PanelInfo& p : kPanels) {
            if (p.region != Region::Window || !s.is_open(p.id)) continue;
            ImGui::SetNextWindowPos(ImVec2(r.view.x + 30.0f, r.top + 30.0f),
                                    ImGuiCond_FirstUseEver);
            ImGui::SetNextWindowSize(ImVec2(520, 420), ImGuiCond_FirstUseEver);
            bool open = true;
            if (ImGui::Begin(p.title, &open)) panel(p.id);
            ImGui::End();
            if (!open) s.set_open(p.id, false);
        }
    }
    const ImVec2 k = io.DisplayFramebufferScale;
    return {uint32_t(float(r.view.x) * k.x), uint32_t(float(r.view.y) * k.y),
            uint32_t(float(r.view.width) * k.x), uint32_t(float(r.view.height) * k.y)};
}

}  // namespace accelscope
