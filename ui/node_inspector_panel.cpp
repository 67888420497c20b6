// Node inspector: the selected node of the active structure. A BVH node: box, depth, primitives,
// its term of the SAH cost, an inner node's BHH13 inefficiency measures (ALGORITHMS.md section 5
// step 1), links to its relatives (clicking one selects it), and its bytes as laid out in memory.
// A kd-tree node: the same with its 8 bytes decoded field by field; a grid cell: its box and
// references.
#include <algorithm>
#include <cstring>
#include <vector>

#include "core/bvh/replay/insertion_replay.h"
#include "ui/active_structure.h"
#include "ui/grid_cell_view.h"
#include "ui/imgui_include.h"
#include "ui/inspector_widgets.h"
#include "ui/kd_node_view.h"
#include "ui/panels.h"

namespace accelscope {

namespace {

// The selected node of the active kd-tree: its 8 bytes decoded field by field (ALGORITHMS.md
// section 3), voxel, depth, primitives, SAH term and links.
void draw_kd_node(ExplorerState& state) {
    const BuiltStructure* active = state.structures.active();
    const KdTree& tree = *state.accel.kd;
    const KdNodeView v = kd_node_view(tree, *state.kd_index, state.selected_node,
                                      active ? active->cost() : SahCost{}, kShownPrims);
    ImGui::Text("node %u: %s, depth %u", v.node, v.leaf ? "leaf" : "inner", v.depth);
    ImGui::Text("voxel min  %.4g %.4g %.4g", v.voxel.min.x, v.voxel.min.y, v.voxel.min.z);
    ImGui::Text("voxel max  %.4g %.4g %.4g", v.voxel.max.x, v.voxel.max.y, v.voxel.max.z);
    ImGui::Text("surface area %.4g", double(v.voxel.area()));
    if (v.leaf)
        prim_list(v.raw.count(), v.prims);
    else
        ImGui::Text("%u references in its subtree, split %c = %.6g", v.refs, "xyz"[v.raw.axis()],
                    double(v.raw.split()));
    const double total = active ? active->summary.cost : 0.0;
    ImGui::Text("SAH contribution %.5f (%.2f%% of %.3f)", v.sah,
                total > 0.0 ? 100.0 * v.sah / total : 0.0, total);
    const size_t count = tree.nodes.size();
    inspector_link(state, "parent", v.parent, count);
    ImGui::SameLine();
    inspector_link(state, "left", v.left, count);
    ImGui::SameLine();
    inspector_link(state, "right", v.right, count);

    ImGui::Separator();
    ImGui::Text("nodes[%u]: 8 bytes at offset %zu", v.node, size_t(v.node) * sizeof(KdNode));
    hex_dump(v.bytes.data(), v.bytes.size(), size_t(v.node) * sizeof(KdNode));
    // Field by field (core decode_kd_node): where the bits sit, what they mean, then the bits.
    for (const KdNodeField& f : v.fields) {
        ImGui::Text("%-15s word %u [%u:%u] -> %s", f.name.c_str(), f.word, f.hi, f.lo,
                    f.meaning.c_str());
        ImGui::TextDisabled("  %s", f.bits.c_str());
    }
}

// The selected cell of the active grid (ALGORITHMS.md section 2).
void draw_grid_cell(const ExplorerState& state) {
    const GridCellView v = grid_cell_view(*state.accel.grid, state.selected_node, kShownPrims);
    ImGui::Text("cell %u: (%u, %u, %u)", v.cell, v.xyz.x, v.xyz.y, v.xyz.z);
    ImGui::Text("min  %.4g %.4g %.4g", v.box.min.x, v.box.min.y, v.box.min.z);
    ImGui::Text("max  %.4g %.4g %.4g", v.box.max.x, v.box.max.y, v.box.max.z);
    prim_list(v.refs, v.prims);
    ImGui::TextDisabled("a grid has no hierarchy: no parent or children");
}

}  // namespace

void draw_node_inspector_panel(ExplorerState& state) {
    if (!ImGui::Begin("Node inspector")) {
        ImGui::End();
        return;
    }
    if (!has_selection(state)) {
        ImGui::TextDisabled(state.accel.kind == StructureKind::Grid
                                ? "no cell selected: pick one in the tree view or click the mesh"
                                : "no node selected: pick one in the tree or click the mesh");
        ImGui::End();
        return;
    }
    if (state.accel.kind == StructureKind::Kdtree && state.kd_index) {
        draw_kd_node(state);
        ImGui::End();
        return;
    }
    if (state.accel.kind == StructureKind::Grid) {
        draw_grid_cell(state);
        ImGui::End();
        return;
    }
    const Bvh* bvh = state.tree.get();
    if (!bvh || !state.tree_index) {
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
        const auto first = bvh->prim_index.begin() + node.first;
        prim_list(node.count(),
                  std::vector<uint32_t>(first, first + std::min(node.count(), kShownPrims)));
    } else {
        ImGui::Text("%u primitives in its subtree, split axis %c", index.prims[n],
                    "xyz?"[node.axis()]);
    }
    const double sah = sah_contribution(*bvh, n, state.built_params.cost);
    ImGui::Text("SAH contribution %.5f (%.2f%% of %.3f)", sah,
                state.stats.sah_cost > 0.0 ? 100.0 * sah / state.stats.sah_cost : 0.0,
                state.stats.sah_cost);

    if (!node.is_leaf()) {
        // BHH13 inefficiency (section 5 step 1) from the node's and its children's boxes; the
        // measure the optimisation selects by is marked.
        const InefficiencyMeasures m = inefficiency_measures(
            double(node.box().area()), double(bvh->nodes[node.left()].box().area()),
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
            ImGui::SetTooltip(
                "M_sum = SA(N) / mean SA(children), M_min = SA(N) / min SA(children), "
                "M_area = SA(N), M_comb = M_sum * M_min * M_area; * = the measure selected");
    }

    const size_t count = bvh->nodes.size();
    const uint32_t parent = n < bvh->parents.size() ? bvh->parents[n] : kInvalidId;
    inspector_link(state, "parent", parent, count);
    ImGui::SameLine();
    inspector_link(state, "sibling", n == 0 ? kInvalidId : Bvh::sibling(n), count);
    inspector_link(state, "left", node.is_leaf() ? kInvalidId : node.left(), count);
    ImGui::SameLine();
    inspector_link(state, "right", node.is_leaf() ? kInvalidId : node.right(), count);

    ImGui::Separator();
    ImGui::Text("nodes[%u]: 32 bytes at offset %zu", n, size_t(n) * sizeof(BvhNode));
    hex_dump(&node, sizeof(BvhNode), size_t(n) * sizeof(BvhNode));
    ImGui::TextDisabled("row 1: bmin f32 x3, first u32");
    ImGui::TextDisabled("row 2: bmax f32 x3, count_axis u32");
    ImGui::Text("first      %u (%s)", node.first,
                node.is_leaf() ? "offset into prim_index" : "left child");
    ImGui::Text("count_axis 0x%08x: count %u, axis %u", node.count_axis, node.count(), node.axis());
    ImGui::Text("parents[%u]: 4 bytes at offset %zu", n, size_t(n) * sizeof(uint32_t));
    hex_dump(&parent, sizeof parent, size_t(n) * sizeof(uint32_t));
    if (parent == kInvalidId) ImGui::TextDisabled("0xffffffff: the root has no parent");
    ImGui::End();
}

}  // namespace accelscope
