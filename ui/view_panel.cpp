// View panel: what the 3D view shows and the camera reset (to the benchmark camera, the one the
// CPU renderer and the benchmarks use).
#include <algorithm>

#include "core/accel/traversals.h"
#include "core/render/color_map.h"
#include "core/render/render_modes.h"
#include "render/mesh_renderer.h"
#include "ui/imgui_include.h"
#include "ui/panels.h"
#include "ui/param_widgets.h"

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

// Each tracer's Mrays/s on this view, and the button that times them all in turn.
void draw_tracer_speeds(ViewState& v, const ViewStatus& status) {
    if (status.tracers_to_time > 0) {
        ImGui::TextDisabled("timing every tracer: %zu to go", status.tracers_to_time);
    } else if (ImGui::SmallButton("time every tracer")) {
        v.time_tracers = true;
    }
    tooltip(
        "trace this view with every tracer of the structure's kind in turn (CPU traversals, GPU "
        "kernels, Embree), then return to the chosen one; the table keeps each one's last full "
        "pass until the camera, mode, size or structure changes");
    if (status.tracer_speeds.size() < 2) return;
    if (ImGui::BeginTable("tracer speeds", 3, ImGuiTableFlags_SizingFixedFit)) {
        const double best =
            std::max_element(
                status.tracer_speeds.begin(), status.tracer_speeds.end(),
                [](const TracerSpeed& a, const TracerSpeed& b) { return a.mrays < b.mrays; })
                ->mrays;
        for (const TracerSpeed& r : status.tracer_speeds) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(r.tracer.c_str());
            ImGui::TableNextColumn();
            if (r.mrays == best)
                ImGui::TextColored(ImVec4(0.4f, 1.0f, 0.4f, 1.0f), "%.2f Mrays/s", r.mrays);
            else
                ImGui::Text("%.2f Mrays/s", r.mrays);
            ImGui::TableNextColumn();
            ImGui::TextDisabled("%s", r.kernel.c_str());
        }
        ImGui::EndTable();
    }
}

}  // namespace

void draw_view_panel(ViewState& v, const ViewStatus& status, bool has_selection, Commands& out) {
    ImGui::Checkbox("ray traced", &v.raytrace);
    tooltip("show the CPU ray tracer's image of this camera");
    if (v.raytrace) {
        if (ImGui::BeginCombo("mode", render_mode_name(v.raytrace_mode))) {
            for (RenderMode m : render_modes())
                if (ImGui::Selectable(render_mode_name(m), m == v.raytrace_mode))
                    v.raytrace_mode = m;
            ImGui::EndCombo();
        }
        // The tracer: CPU scalar or SIMD traversals of the active kind, or Embree's; the ISA.
        const bool external =
            std::find(status.external_tracers.begin(), status.external_tracers.end(),
                      v.raytrace_traversal) != status.external_tracers.end();
        const Traversal t = parse_traversal(status.raytrace_kind, v.raytrace_traversal)
                                .value_or(default_traversal(status.raytrace_kind));
        if (ImGui::BeginCombo("tracer",
                              external ? v.raytrace_traversal.c_str() : traversal_name(t))) {
            for (Traversal c : traversals_of(status.raytrace_kind)) {
                if (ImGui::Selectable(traversal_name(c), !external && c == t))
                    v.raytrace_traversal = traversal_name(c);
                tooltip(traversal_row(c).summary);
            }
            for (const std::string& name : status.external_tracers) {
                if (ImGui::Selectable(name.c_str(), v.raytrace_traversal == name))
                    v.raytrace_traversal = name;
                tooltip(name == "gpu-dacrt"
                            ? "divide-and-conquer ray tracing (Mora 2011) through VBHH13's task "
                              "pool on this window's GPU: rays and triangles split together, "
                              "cell by cell; no structure traversed"
                        : name.rfind("gpu-", 0) == 0
                            ? "GLSL compute kernel on this window's GPU, one invocation per pixel"
                        : name == "embree8" ? "Embree 3, rtcIntersect8 on 8 pixels of a tile row"
                                            : "Embree 3, rtcIntersect1 per pixel");
            }
            ImGui::EndCombo();
        }
        ImGui::BeginDisabled(external);  // Embree and the GPU choose their own kernels
        const char* isa_label = v.raytrace_isa ? isa_name(*v.raytrace_isa) : "auto";
        if (ImGui::BeginCombo("isa", isa_label)) {
            if (ImGui::Selectable("auto", !v.raytrace_isa)) v.raytrace_isa.reset();
            for (Isa i : {Isa::Scalar, Isa::Sse42, Isa::Avx2, Isa::Avx512}) {
                if (!isa_supported(i)) continue;
                if (ImGui::Selectable(isa_name(i), v.raytrace_isa == i)) v.raytrace_isa = i;
            }
            ImGui::EndCombo();
        }
        tooltip("instruction set of the wide BVHs' simd kernels (auto: the best this CPU has)");
        ImGui::EndDisabled();
        if (status.raytrace_running)
            ImGui::ProgressBar(float(status.raytrace_progress), ImVec2(-1, 0), "tracing");
        else {
            ImGui::TextDisabled("kernel: %s", status.raytrace_kernel.c_str());
            ImGui::TextDisabled("traced %.1f Mrays/s", status.raytrace_mrays);
        }
        draw_tracer_speeds(v, status);
        if (!status.raytrace_info.empty()) ImGui::TextDisabled("%s", status.raytrace_info.c_str());
        if (status.raytrace_gpu) {
            ImGui::Checkbox("difference with the CPU", &v.raytrace_difference);
            tooltip(
                "the GPU's hits against the CPU's for the same rays: matching pixels dimmed, "
                "another primitive red, t off by more than 1e-6 (relative) orange; click one "
                "to step through its ray");
            if (!status.raytrace_difference.empty()) {
                ImGui::PushTextWrapPos(0.0f);
                ImGui::TextUnformatted(status.raytrace_difference.c_str());
                ImGui::PopTextWrapPos();
            }
        }
        if (!status.raytrace_note.empty()) {
            ImGui::PushTextWrapPos(0.0f);
            ImGui::TextColored(ImVec4(1, 0.85f, 0.2f, 1), "%s", status.raytrace_note.c_str());
            ImGui::PopTextWrapPos();
        }
        if (status.raytrace_pass_scale > 1)
            ImGui::TextDisabled("showing the 1/%u resolution pass", status.raytrace_pass_scale);
        if (is_heatmap(v.raytrace_mode))
            draw_heatmap_bar(heatmap_label(v.raytrace_mode), status.raytrace_scale);
    }
    // The raster mesh options; the ray tracer draws the mesh itself.
    ImGui::BeginDisabled(v.raytrace);
    ImGui::Checkbox("mesh", &v.view.show_mesh);
    ImGui::SameLine();
    ImGui::Checkbox("wireframe", &v.view.wireframe);
    int shading = v.view.smooth ? 1 : 0;
    ImGui::RadioButton("flat", &shading, 0);
    ImGui::SameLine();
    ImGui::RadioButton("smooth", &shading, 1);
    v.view.smooth = shading == 1;
    ImGui::ColorEdit3("background", &v.view.background.x, ImGuiColorEditFlags_NoInputs);
    ImGui::Checkbox("simplified mesh while moving", &v.view.lod_while_moving);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "meshes over %zu triangles are drawn as a clustered stand-in of at most %zu triangles\n"
            "while the camera moves, and in full as soon as it stops",
            MeshRenderer::kLodThreshold, MeshRenderer::kLodTriangles);
    ImGui::EndDisabled();
    if (ImGui::Button("Reset camera")) out.push(CommandKind::ResetCamera);
    ImGui::SameLine();
    if (ImGui::Button("Frame all")) out.push(CommandKind::FrameAll);
    ImGui::SameLine();
    ImGui::BeginDisabled(!has_selection);
    if (ImGui::Button("Frame selection")) out.push(CommandKind::FrameSelection);
    ImGui::EndDisabled();
    ImGui::Checkbox("fly camera", &v.fly_camera);
    if (v.fly_camera) {
        ImGui::TextDisabled("WASD: move, Q/E: down/up");
        ImGui::TextDisabled("right drag: look, wheel: zoom");
    } else {
        ImGui::TextDisabled("left drag: orbit, right drag: pan");
        ImGui::TextDisabled("wheel: zoom");
    }
    ImGui::TextDisabled("F12: screenshot, Tab: hide the panels");
}

}  // namespace accelscope
