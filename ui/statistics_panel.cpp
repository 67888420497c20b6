// Statistics panel: the scene, the active structure of any kind (core compute_accel_stats: the
// figures every kind has, named as its kind row names them, then the kind's own fields, and the
// time its upload to the GPU tracer took when one traces the view) and the frame time.
#include <string>

#include "core/accel/structure_kinds.h"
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

void draw_statistics_panel(const SceneInfo& scene, const BuiltStructure* active, double frame_ms,
                           double gpu_upload_seconds) {
    if (!ImGui::BeginTable("stats", 2, ImGuiTableFlags_RowBg)) return;
    using ull = unsigned long long;
    row("scene", "%s", scene.name.c_str());
    row("triangles", "%llu", ull(scene.triangles));
    if (active) {
        const AccelStats& a = active->summary;
        const StructureKindRow& k = kind_row(active->kind());
        row("structure", "%s", active->name.c_str());
        row(k.node_word, "%llu", ull(a.nodes));
        row(k.leaf_word, "%llu", ull(a.leaves));
        if (k.has_depth) row("depth", "%u", a.depth_max);
        for (const StatField& f : a.fields)
            if (f.in_panel) row(f.label, "%s", f.text().c_str());
        row(k.cost_word, "%.3f", a.cost);
        row("memory", "%.2f MiB", double(a.memory_bytes) / (1024.0 * 1024.0));
        row("build", "%.3f s", active->seconds);
        if (gpu_upload_seconds >= 0.0) row("gpu upload", "%.4f s", gpu_upload_seconds);
    }
    row("frame", "%.2f ms", frame_ms);
    ImGui::EndTable();
}

}  // namespace accelscope
