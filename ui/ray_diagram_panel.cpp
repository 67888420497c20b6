// The Ray diagram panel (issue 19; ui/ray_diagram.h): the stepper's current step as lecture slides
// draw it, in the plane through the ray, with the 3D overlay's colours; it follows the stepper's
// position and the compared traversal, turns the plane about the ray, zooms (wheel) and pans
// (drag), and exports the figure as SVG.
#include <fstream>

#include "ui/imgui_include.h"
#include "ui/panels.h"
#include "ui/stepper_colors.h"

namespace accelscope {

namespace {

ImU32 color_of(Rgba8 c, float alpha = 1.0f) { return IM_COL32(c.r, c.g, c.b, int(alpha * 255.0f)); }

void draw_figure(StepperState& s, ImVec2 size) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 o = ImGui::GetCursorScreenPos();
    s.diagram_canvas = glm::vec4(o.x, o.y, size.x, size.y);  // a step export captures it
    ImGui::InvisibleButton("##diagram", size);
    const bool hovered = ImGui::IsItemHovered();
    if (hovered && ImGui::GetIO().MouseWheel != 0.0f)
        s.diagram_zoom =
            std::clamp(s.diagram_zoom * std::pow(1.15f, ImGui::GetIO().MouseWheel), 0.05f, 200.0f);
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        s.diagram_pan.x += ImGui::GetIO().MouseDelta.x;
        s.diagram_pan.y += ImGui::GetIO().MouseDelta.y;
    }
    dl->AddRectFilled(o, ImVec2(o.x + size.x, o.y + size.y), IM_COL32(24, 26, 32, 255));
    dl->PushClipRect(o, ImVec2(o.x + size.x, o.y + size.y), true);
    const DiagramView v = fit_view(s.diagram, size.x, size.y, s.diagram_zoom, s.diagram_pan);
    const auto px = [&](const glm::vec2& p) {
        const glm::vec2 q = v.to_pixel(p);
        return ImVec2(o.x + q.x, o.y + q.y);
    };
    for (const DiagramShape& sh : s.diagram.shapes) {
        if (sh.kind == DiagramShape::Kind::Polygon) {
            std::vector<ImVec2> pts;
            for (const glm::vec2& p : sh.points) pts.push_back(px(p));
            dl->AddConvexPolyFilled(pts.data(), int(pts.size()), color_of(sh.color, 0.12f));
            dl->AddPolyline(pts.data(), int(pts.size()), color_of(sh.color), ImDrawFlags_Closed,
                            sh.width);
        } else if (sh.kind == DiagramShape::Kind::Line && sh.points.size() == 2) {
            dl->AddLine(px(sh.points[0]), px(sh.points[1]), color_of(sh.color), sh.width);
        } else if (sh.kind == DiagramShape::Kind::Mark && !sh.points.empty()) {
            const ImVec2 a = px(sh.points[0]);
            dl->AddLine(ImVec2(a.x, a.y - 7), ImVec2(a.x, a.y + 7), color_of(sh.color), 2.0f);
            if (!sh.text.empty())
                dl->AddText(ImVec2(a.x + 3, sh.below ? a.y + 8 : a.y - 22), color_of(sh.color),
                            sh.text.c_str());
        }
    }
    dl->PopClipRect();
}

// Steps from .. to as a GIF or numbered PNGs, of the 3D view, this figure or both.
void export_row(StepperState& s, Commands& out) {
    const int end = int(s.end_position());
    ImGui::SetNextItemWidth(70.0f);
    ImGui::DragInt("##from", &s.export_from, 0.2f, 0, end, "from %d");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70.0f);
    if (s.export_to == 0) s.export_to = end;
    ImGui::DragInt("##to", &s.export_to, 0.2f, 0, end, "to %d");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90.0f);
    ImGui::Combo("##of", &s.export_of, "view\0diagram\0both\0");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(140.0f);
    ImGui::InputText("##export", &s.export_path);
    ImGui::SameLine();
    if (ImGui::Button("export steps")) out.push(CommandKind::ExportSteps, 0, s.export_path);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "each step from..to as a frame: a path ending in .gif gives an animated "
            "GIF, any other a folder of numbered PNGs");
}

}  // namespace

void draw_ray_diagram_panel(StepperState& s, Commands& out) {
    if (!s.has_trace()) {
        ImGui::TextDisabled("step a ray in the Stepper panel: its plane is drawn here");
        return;
    }
    ImGui::SetNextItemWidth(180.0f);
    ImGui::SliderFloat("plane about the ray", &s.diagram_angle, -180.0f, 180.0f, "%.0f deg");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("0: the plane holds the ray and the camera's up vector");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120.0f);
    ImGui::SliderFloat("zoom", &s.diagram_zoom, 0.05f, 200.0f, "%.2fx",
                       ImGuiSliderFlags_Logarithmic);
    ImGui::SameLine();
    if (ImGui::Button("fit")) {
        s.diagram_zoom = 1.0f;
        s.diagram_pan = glm::vec2(0.0f);
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(160.0f);
    ImGui::InputText("##svg", &s.diagram_svg);
    ImGui::SameLine();
    if (ImGui::Button("export SVG")) {
        std::ofstream out(s.diagram_svg);
        out << ray_diagram_svg(s.diagram, 900, 480, "accelscope ray diagram");
        s.diagram_note = out ? "wrote " + s.diagram_svg : s.diagram_svg + ": cannot be written";
    }
    if (!s.diagram_note.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", s.diagram_note.c_str());
    }
    export_row(s, out);
    const float lines = float(s.diagram.state.size()) * ImGui::GetTextLineHeightWithSpacing();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    draw_figure(s, ImVec2(std::max(avail.x, 50.0f), std::max(avail.y - lines - 4.0f, 60.0f)));
    for (const std::string& line : s.diagram.state) ImGui::TextUnformatted(line.c_str());
    ImGui::TextDisabled("%zu sections", s.diagram.sections);
}

}  // namespace accelscope
