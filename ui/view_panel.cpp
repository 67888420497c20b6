// View panel: what the 3D view shows and the camera reset (to the benchmark camera, the one the
// CPU renderer and the benchmarks use).
#include <algorithm>

#include "core/render/color_map.h"
#include "core/render/render_modes.h"
#include "render/mesh_renderer.h"
#include "ui/active_structure.h"
#include "ui/imgui_include.h"
#include "ui/panels.h"

namespace accelscope {

namespace {

// The heatmap's colour map from 0 to `scale` counts, as core render() maps the counts.
void draw_heatmap_bar(const char* label, uint32_t scale) {
    constexpr int kSteps = 64;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x, height = 12.0f;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (int i = 0; i < kSteps; ++i) {
        const Rgba8 c = viridis((float(i) + 0.5f) / float(kSteps));
        dl->AddRectFilled(ImVec2(origin.x + width * float(i) / kSteps, origin.y),
                          ImVec2(origin.x + width * float(i + 1) / kSteps, origin.y + height),
                          IM_COL32(c.r, c.g, c.b, 255));
    }
    ImGui::Dummy(ImVec2(width, height));
    ImGui::Text("0");
    ImGui::SameLine();
    ImGui::TextDisabled("%s", label);
    ImGui::SameLine(std::max(0.0f, width - 40.0f));
    ImGui::Text("%u", scale);
}

}  // namespace

void draw_view_panel(ExplorerState& state) {
    if (!ImGui::Begin("View")) {
        ImGui::End();
        return;
    }
    ImGui::Checkbox("ray traced", &state.raytrace);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("show the CPU ray tracer's image of this camera");
    if (state.raytrace) {
        if (ImGui::BeginCombo("mode", render_mode_name(state.raytrace_mode))) {
            for (RenderMode m : render_modes())
                if (ImGui::Selectable(render_mode_name(m), m == state.raytrace_mode))
                    state.raytrace_mode = m;
            ImGui::EndCombo();
        }
        if (state.raytrace_running)
            ImGui::ProgressBar(float(state.raytrace_progress), ImVec2(-1, 0), "tracing");
        else
            ImGui::TextDisabled("traced");
        if (state.raytrace_pass_scale > 1)
            ImGui::TextDisabled("showing the 1/%u resolution pass", state.raytrace_pass_scale);
        if (is_heatmap(state.raytrace_mode))
            draw_heatmap_bar(heatmap_label(state.raytrace_mode), state.raytrace_scale);
    }
    // The raster mesh options; the ray tracer draws the mesh itself.
    ImGui::BeginDisabled(state.raytrace);
    ImGui::Checkbox("mesh", &state.view.show_mesh);
    ImGui::SameLine();
    ImGui::Checkbox("wireframe", &state.view.wireframe);
    int shading = state.view.smooth ? 1 : 0;
    ImGui::RadioButton("flat", &shading, 0);
    ImGui::SameLine();
    ImGui::RadioButton("smooth", &shading, 1);
    state.view.smooth = shading == 1;
    ImGui::ColorEdit3("background", &state.view.background.x, ImGuiColorEditFlags_NoInputs);
    ImGui::Checkbox("simplified mesh while moving", &state.view.lod_while_moving);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "meshes over %zu triangles are drawn as a clustered stand-in of at most %zu triangles\n"
            "while the camera moves, and in full as soon as it stops",
            MeshRenderer::kLodThreshold, MeshRenderer::kLodTriangles);
    ImGui::EndDisabled();
    if (ImGui::Button("Reset camera")) state.reset_camera_requested = true;
    ImGui::SameLine();
    if (ImGui::Button("Frame all")) state.frame_all_requested = true;
    ImGui::SameLine();
    ImGui::BeginDisabled(!has_selection(state));
    if (ImGui::Button("Frame selection")) state.frame_selection_requested = true;
    ImGui::EndDisabled();
    ImGui::Checkbox("fly camera", &state.fly_camera);
    if (state.fly_camera) {
        ImGui::TextDisabled("WASD: move, Q/E: down/up");
        ImGui::TextDisabled("right drag: look, wheel: zoom");
    } else {
        ImGui::TextDisabled("left drag: orbit, right drag: pan");
        ImGui::TextDisabled("wheel: zoom");
    }
    ImGui::TextDisabled("F12: screenshot");
    ImGui::End();
}

}  // namespace accelscope
