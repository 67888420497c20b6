// Statistics panel: the scene, the active structure of any kind (core compute_accel_stats: the
// common figures, then the kind's own) and the frame time.
#include <string>

#include "ui/imgui_include.h"
#include "ui/panels.h"

namespace accelscope {

namespace {

void row(const char* name, const char* fmt, auto value) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::Text(fmt, value);
}

}  // namespace

void draw_statistics_panel(const ExplorerState& state) {
    if (!ImGui::Begin("Statistics")) {
        ImGui::End();
        return;
    }
    if (ImGui::BeginTable("stats", 2, ImGuiTableFlags_RowBg)) {
        using ull = unsigned long long;
        row("scene", "%s", state.scene_name.c_str());
        row("triangles", "%llu", ull(state.scene_triangles));
        // As many rows as the BVH always had, so the View panel placed below does not cover them.
        if (const BuiltStructure* active = state.structures.active()) {
            const AccelStats& a = active->summary;
            row("structure", "%s", active->name.c_str());
            if (a.grid) {
                row("resolution", "%s",
                    (std::to_string(a.grid->res.x) + "x" + std::to_string(a.grid->res.y) + "x" +
                     std::to_string(a.grid->res.z))
                        .c_str());
                row("non-empty cells", "%s",
                    (std::to_string(a.leaves) + " of " + std::to_string(a.nodes)).c_str());
                row("refs / triangle", "%.2f", a.grid->refs_per_triangle);
                row("max refs in a cell", "%u", a.grid->max_refs);
                row("expected cost", "%.3f", a.cost);
            } else {
                row("nodes", "%llu", ull(a.nodes));
                row("leaves", "%llu", ull(a.leaves));
                row("depth", "%u", a.depth_max);
                if (a.bvh) row("mean leaf depth", "%.2f", a.bvh->depth_avg);
                if (a.kd)
                    row("dup refs / empty", "%s",
                        (std::to_string(a.kd->duplicated_refs) + " / " +
                         std::to_string(a.kd->empty_leaves))
                            .c_str());
                row("SAH cost", "%.3f", a.cost);
            }
            row("memory", "%.2f MiB", double(a.memory_bytes) / (1024.0 * 1024.0));
            row("build", "%.3f s", active->seconds);
        }
        row("frame", "%.2f ms", state.frame_ms);
        ImGui::EndTable();
    }
    ImGui::End();
}

}  // namespace accelscope
