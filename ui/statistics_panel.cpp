// Statistics panel: the scene, the active BVH (core compute_stats) and the frame time.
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
        if (state.has_bvh) {
            const BvhStats& s = state.stats;
            row("builder", "%s", builder_name(state.built_params.builder));
            row("nodes", "%llu", ull(s.nodes));
            row("leaves", "%llu", ull(s.leaves));
            row("depth", "%u", s.depth_max);
            row("mean leaf depth", "%.2f", s.depth_avg);
            row("SAH cost", "%.3f", s.sah_cost);
            row("memory", "%.2f MiB", double(s.memory_bytes) / (1024.0 * 1024.0));
            row("build", "%.3f s", state.build_seconds);
        }
        row("frame", "%.2f ms", state.frame_ms);
        ImGui::EndTable();
    }
    ImGui::End();
}

}  // namespace accelscope
