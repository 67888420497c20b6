// Structures panel: the comparison table of the built structures of every kind side by side
// (nodes or cells, leaves or non-empty cells, depth, cost per ALGORITHMS.md section 1 for each
// kind as AccelStats computes it, memory, build time, and the kind's own figures: duplicated
// references and empty leaves of a kd-tree, a grid's resolution), a radio button on each name to
// make one active and a button to delete one.
#include <cstddef>
#include <optional>
#include <vector>

#include "ui/imgui_include.h"
#include "ui/panels.h"
#include "ui/param_widgets.h"

namespace accelscope {

namespace {

void parameters_tooltip(const BuiltStructure& s) {
    switch (s.kind) {
        case StructureKind::Bvh: {
            ImGui::SetTooltip("%s  %s", builder_name(s.params.builder),
                              parameter_summary(s.params).c_str());
            break;
        }
        case StructureKind::Kdtree: {
            const KdBuildParams& p = s.kd_params;
            ImGui::SetTooltip("K_T %.3f  K_I %.3f  empty bonus %.3f  max depth %u%s  min leaf %u%s",
                              p.cost.kt, p.cost.ki, p.empty_bonus, p.max_depth,
                              p.max_depth == 0 ? " (auto)" : "", p.min_leaf,
                              p.ropes ? "  ropes" : "");
            break;
        }
        case StructureKind::Grid: {
            const GridBuildParams& p = s.grid_params;
            ImGui::SetTooltip("lambda %.2f  max resolution %u  %s overlap", p.lambda,
                              p.max_resolution, p.exact_overlap ? "exact" : "bounding-box");
            break;
        }
    }
}

}  // namespace

void draw_structures_panel(ExplorerState& state) {
    if (!ImGui::Begin("Structures")) {
        ImGui::End();
        return;
    }
    StructureList& list = state.structures;
    if (list.empty()) ImGui::TextDisabled("nothing built yet: press Build in the Structure panel");
    constexpr ImGuiTableFlags kFlags =
        ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit;
    std::optional<size_t> remove, activate;
    // The kd-tree and grid columns only when such a structure is in the list; units sit in the
    // headers and the radio button carries the name, so BVHs, kd-trees and grids together fit
    // the panel's default width (tests/ui/test_structures_table.cpp).
    bool has_kd = false, has_grid = false;
    for (const BuiltStructure& s : list.items()) {
        has_kd |= s.summary.kd.has_value();
        has_grid |= s.summary.grid.has_value();
    }
    struct Column {
        const char* name;
        const char* tip;
    };
    std::vector<Column> cols = {
        {"structure", "the radio button makes a structure active; hover a name for its parameters"},
        {"nodes", "nodes (grid: cells)"},
        {"leaves", "leaves (grid: non-empty cells)"},
        {"depth", "deepest leaf"},
        {"cost",
         "SAH cost of a tree, expected cost of a random line for a grid (ALGORITHMS.md section 1)"},
        {"MiB", "memory in MiB"},
        {"build s", "build time in seconds"}};
    if (has_kd) {
        cols.push_back({"dup refs", "kd-tree: primitive references beyond one per primitive"});
        cols.push_back({"empty", "kd-tree: leaves without primitives"});
    }
    if (has_grid) cols.push_back({"grid res", "grid: cells per axis"});
    cols.push_back({"", "delete the structure"});
    if (!list.empty() &&
        ImGui::BeginTable("structures", int(cols.size()), kFlags | ImGuiTableFlags_ScrollX)) {
        for (const Column& c : cols) ImGui::TableSetupColumn(c.name);
        ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
        for (size_t c = 0; c < cols.size(); ++c) {
            ImGui::TableSetColumnIndex(int(c));
            ImGui::TableHeader(cols[c].name);
            tooltip(cols[c].tip);
        }
        using ull = unsigned long long;
        for (size_t i = 0; i < list.size(); ++i) {
            const BuiltStructure& s = list.items()[i];
            ImGui::PushID(int(s.serial));
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            if (ImGui::RadioButton(s.name.c_str(), i == list.active_index())) activate = i;
            if (ImGui::IsItemHovered()) parameters_tooltip(s);
            const AccelStats& a = s.summary;
            ImGui::TableNextColumn();
            ImGui::Text("%llu", ull(a.nodes));
            ImGui::TableNextColumn();
            ImGui::Text("%llu", ull(a.leaves));
            if (a.grid && ImGui::IsItemHovered()) ImGui::SetTooltip("non-empty cells");
            ImGui::TableNextColumn();
            if (a.grid)
                ImGui::TextDisabled("-");
            else
                ImGui::Text("%u", a.depth_max);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", a.cost);
            if (a.grid && ImGui::IsItemHovered())
                ImGui::SetTooltip(
                    "expected cost of a random line: K_T * cells + K_I * references stabbed");
            ImGui::TableNextColumn();
            ImGui::Text("%.2f", double(a.memory_bytes) / (1024.0 * 1024.0));
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", s.seconds);
            if (has_kd) {
                ImGui::TableNextColumn();
                if (a.kd)
                    ImGui::Text("%llu", ull(a.kd->duplicated_refs));
                else
                    ImGui::TextDisabled("-");
                ImGui::TableNextColumn();
                if (a.kd)
                    ImGui::Text("%llu", ull(a.kd->empty_leaves));
                else
                    ImGui::TextDisabled("-");
            }
            if (has_grid) {
                ImGui::TableNextColumn();
                if (a.grid)
                    ImGui::Text("%ux%ux%u", a.grid->res.x, a.grid->res.y, a.grid->res.z);
                else
                    ImGui::TextDisabled("-");
            }
            ImGui::TableNextColumn();
            if (ImGui::SmallButton("delete")) remove = i;
            ImGui::PopID();
        }
        ImGui::EndTable();
    }
    // After the table, so the rows drawn this frame match the list they were drawn from.
    if (activate) list.set_active(*activate);
    if (remove) list.remove(*remove);
    ImGui::End();
}

}  // namespace accelscope
