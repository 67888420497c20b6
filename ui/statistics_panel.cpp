// Statistics panel: the scene, the active structure of any kind (core compute_accel_stats: the
// figures every kind has, named as its kind row names them, then the kind's own fields, and the
// time its upload to the GPU tracer took when one traces the view) and the frame time.
#include <string>

#include "core/accel/structure_kinds.h"
#include "core/bvh/build/gpu_pool_log.h"
#include "core/text_format.h"
#include "ui/imgui_include.h"
#include "ui/panels.h"
#include "ui/plot.h"

namespace accelscope {

namespace {

void row(const char* name, const char* fmt, auto value) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::Text(fmt, value);
}

// VBHH13's task pool over a gpu-sah build: the task records started per phase and the workgroups
// busy, per slice of the pool's clock (its pops), and the counts.
void draw_task_pool(const GpuPoolLog& log) {
    if (!ImGui::CollapsingHeader("task pool (VBHH13)", ImGuiTreeNodeFlags_DefaultOpen)) return;
    size_t large = 0;
    for (uint8_t p : log.node_phase) large += p == GpuPoolLog::Bin;
    ImGui::TextWrapped(
        "%u task records over %u worker dispatches of %u workgroups%s; %zu of %zu nodes split by "
        "many workgroups in chunks (the rest each by one workgroup)",
        log.tasks, log.rounds, log.workers,
        log.grows ? format_text(" (buffer grown %u times)", log.grows).c_str() : "", large,
        log.node_phase.size());
    const GpuPoolTimeline t = pool_timeline(log, 60);
    const auto series_of = [&](const char* name, ImU32 color, const std::vector<double>& y) {
        PlotSeries p;
        p.name = name;
        p.color = color;
        p.x = t.clock;
        p.y = y;
        return p;
    };
    const PlotSeries small = series_of("small nodes", IM_COL32(90, 170, 255, 255), t.small);
    const PlotSeries bin = series_of("bin chunks", IM_COL32(255, 170, 60, 255), t.bin);
    const PlotSeries part =
        series_of("partition chunks", IM_COL32(140, 220, 120, 255), t.partition);
    PlotSeries busy = series_of("workgroups busy", IM_COL32(230, 110, 200, 255), t.workers);
    busy.right = true;
    PlotOptions o;
    o.x = {"pool clock (tasks popped)", false};
    o.y = {"tasks started", true};
    o.y_right = {"workgroups", false};
    o.height = 200.0f;
    const PlotSeries series[] = {small, bin, part, busy};
    draw_line_plot("pool", series, o);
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
    if (active && active->gpu_pool) draw_task_pool(*active->gpu_pool);
}

}  // namespace accelscope
