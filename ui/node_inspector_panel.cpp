// Node inspector: the selected node of the active BVH: box, depth, primitives, its term of the
// SAH cost, an inner node's BHH13 inefficiency measures (ALGORITHMS.md section 5 step 1), links to its relatives (clicking one selects it), and its bytes as laid out in memory.
#include "core/bvh/insertion_replay.h"
#include "ui/imgui_include.h"
#include "ui/panels.h"

#include <cstring>

namespace accelscope {

namespace {

constexpr uint32_t kShownPrims = 8;  // primitive ids listed before "... and k more"

// A relative's link; `label` = "parent" etc. Disabled when the node has no such relative.
void link(ExplorerState& state, const char* label, uint32_t node, size_t nodes) {
    const bool valid = node < nodes;
    ImGui::BeginDisabled(!valid);
    char text[64];
    if (valid)
        std::snprintf(text, sizeof text, "%s %u", label, node);
    else
        std::snprintf(text, sizeof text, "%s -", label);
    if (ImGui::SmallButton(text) && valid) {
        state.selected_node = node;
        state.reveal_selected = true;
    }
    ImGui::EndDisabled();
}

// `size` bytes at `p` in hex, offset first; 16 per line.
void hex_dump(const void* p, size_t size, size_t offset) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t line = 0; line < size; line += 16) {
        char text[128];
        int len = std::snprintf(text, sizeof text, "%08zx ", offset + line);
        for (size_t i = line; i < size && i < line + 16; ++i)
            len += std::snprintf(text + len, sizeof text - size_t(len), "%s%02x", (i % 4 == 0) ? " " : "", b[i]);
        ImGui::TextUnformatted(text);
    }
}

}  // namespace

void draw_node_inspector_panel(ExplorerState& state) {
    if (!ImGui::Begin("Node inspector")) {
        ImGui::End();
        return;
    }
    const Bvh* bvh = state.tree.get();
    if (!bvh || !state.tree_index || state.selected_node >= bvh->nodes.size()) {
        ImGui::TextDisabled("no node selected: pick one in the tree or click the mesh");
        ImGui::End();
        return;
    }
    const uint32_t n = state.selected_node;
    const BvhNode& node = bvh->nodes[n];
    const BvhIndex& index = *state.tree_index;
    ImGui::Text("node %u: %s, depth %u", n, node.is_leaf() ? "leaf" : "inner", index.depth[n]);
    ImGui::Text("min  %.4g %.4g %.4g", node.bmin.x, node.bmin.y, node.bmin.z);
    ImGui::Text("max  %.4g %.4g %.4g", node.bmax.x, node.bmax.y, node.bmax.z);
    ImGui::Text("surface area %.4g", double(node.box().area()));
    if (node.is_leaf()) {
        ImGui::Text("%u primitives:", node.count());
        for (uint32_t i = 0; i < node.count() && i < kShownPrims; ++i) {
            ImGui::SameLine();
            ImGui::Text("%u", bvh->prim_index[node.first + i]);
        }
        if (node.count() > kShownPrims) {
            ImGui::SameLine();
            ImGui::Text("... and %u more", node.count() - kShownPrims);
        }
    } else {
        ImGui::Text("%u primitives in its subtree, split axis %c", index.prims[n], "xyz?"[node.axis()]);
    }
    const double sah = sah_contribution(*bvh, n, state.built_params.cost);
    ImGui::Text("SAH contribution %.5f (%.2f%% of %.3f)", sah,
                state.stats.sah_cost > 0.0 ? 100.0 * sah / state.stats.sah_cost : 0.0, state.stats.sah_cost);

    if (!node.is_leaf()) {
        // BHH13 inefficiency (section 5 step 1) from the node's and its children's boxes; the
        // measure the optimisation selects by is marked.
        const InefficiencyMeasures m =
            inefficiency_measures(double(node.box().area()), double(bvh->nodes[node.left()].box().area()),
                                  double(bvh->nodes[node.right()].box().area()));
        const InsertionMeasure used = state.params.insertion.measure;
        const auto row = [&](const char* name, double v, InsertionMeasure which) {
            ImGui::Text("%s%-6s %.5g", used == which ? "* " : "  ", name, v);
        };
        ImGui::TextUnformatted("inefficiency (BHH13):");
        row("M_sum", m.sum, InsertionMeasure::Sum);
        ImGui::SameLine();
        row("M_min", m.min, InsertionMeasure::Min);
        row("M_area", m.area, InsertionMeasure::Area);
        ImGui::SameLine();
        row("M_comb", m.comb, InsertionMeasure::Comb);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("M_sum = SA(N) / mean SA(children), M_min = SA(N) / min SA(children), "
                              "M_area = SA(N), M_comb = M_sum * M_min * M_area; * = the measure selected");
    }

    const size_t count = bvh->nodes.size();
    const uint32_t parent = n < bvh->parents.size() ? bvh->parents[n] : kInvalidId;
    link(state, "parent", parent, count);
    ImGui::SameLine();
    link(state, "sibling", n == 0 ? kInvalidId : Bvh::sibling(n), count);
    link(state, "left", node.is_leaf() ? kInvalidId : node.left(), count);
    ImGui::SameLine();
    link(state, "right", node.is_leaf() ? kInvalidId : node.right(), count);

    ImGui::Separator();
    ImGui::Text("nodes[%u]: 32 bytes at offset %zu", n, size_t(n) * sizeof(BvhNode));
    hex_dump(&node, sizeof(BvhNode), size_t(n) * sizeof(BvhNode));
    ImGui::TextDisabled("row 1: bmin f32 x3, first u32");
    ImGui::TextDisabled("row 2: bmax f32 x3, count_axis u32");
    ImGui::Text("first      %u (%s)", node.first, node.is_leaf() ? "offset into prim_index" : "left child");
    ImGui::Text("count_axis 0x%08x: count %u, axis %u", node.count_axis, node.count(), node.axis());
    ImGui::Text("parents[%u]: 4 bytes at offset %zu", n, size_t(n) * sizeof(uint32_t));
    hex_dump(&parent, sizeof parent, size_t(n) * sizeof(uint32_t));
    if (parent == kInvalidId)
        ImGui::TextDisabled("0xffffffff: the root has no parent");
    ImGui::End();
}

}  // namespace accelscope
