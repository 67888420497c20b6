// Structures panel: the comparison table of the built structures (nodes, leaves, depth, SAH cost,
// memory, build time), a radio button per row to make one active and a button to delete one.
#include "ui/imgui_include.h"
#include "ui/panels.h"

#include <cstddef>
#include <optional>

namespace accelscope {

void draw_structures_panel(ExplorerState& state) {
    if (!ImGui::Begin("Structures")) {
        ImGui::End();
        return;
    }
    StructureList& list = state.structures;
    if (list.empty()) ImGui::TextDisabled("nothing built yet: press Build in the Structure panel");
    constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders |
                                       ImGuiTableFlags_SizingFixedFit;
    std::optional<size_t> remove, activate;
    if (!list.empty() && ImGui::BeginTable("structures", 9, kFlags)) {
        ImGui::TableSetupColumn("active");
        ImGui::TableSetupColumn("name");
        ImGui::TableSetupColumn("nodes");
        ImGui::TableSetupColumn("leaves");
        ImGui::TableSetupColumn("depth");
        ImGui::TableSetupColumn("SAH cost");
        ImGui::TableSetupColumn("memory");
        ImGui::TableSetupColumn("build");
        ImGui::TableSetupColumn("");
        ImGui::TableHeadersRow();
        using ull = unsigned long long;
        for (size_t i = 0; i < list.size(); ++i) {
            const BuiltStructure& s = list.items()[i];
            ImGui::PushID(int(s.serial));
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            if (ImGui::RadioButton("##active", i == list.active_index())) activate = i;
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(s.name.c_str());
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("K_T %.3f  K_I %.3f  max leaf %u  min leaf %u  bins %u  max depth %u%s",
                                  s.params.cost.kt, s.params.cost.ki, s.params.max_leaf,
                                  s.params.min_leaf, s.params.bins, s.params.max_depth,
                                  s.params.parallel ? "" : "  serial");
            ImGui::TableNextColumn();
            ImGui::Text("%llu", ull(s.stats.nodes));
            ImGui::TableNextColumn();
            ImGui::Text("%llu", ull(s.stats.leaves));
            ImGui::TableNextColumn();
            ImGui::Text("%u", s.stats.depth_max);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", s.stats.sah_cost);
            ImGui::TableNextColumn();
            ImGui::Text("%.2f MiB", double(s.stats.memory_bytes) / (1024.0 * 1024.0));
            ImGui::TableNextColumn();
            ImGui::Text("%.3f s", s.seconds);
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
