// Tree view: the active BVH as a lazily expanded tree. Only open nodes' children become rows: the
// visible rows are flattened in depth-first order each frame and ImGuiListClipper draws just the
// ones on screen, so a tree of millions of nodes costs what its open part costs.
#include "ui/imgui_include.h"
#include "ui/panels.h"

#include <algorithm>
#include <vector>

namespace accelscope {

namespace {

// Narrower than ImGui's IndentSpacing: BVHs are 20-60 levels deep and each row names its depth.
constexpr float kIndentPerLevel = 8.0f;

// The rows shown: the root, and the children of every open inner node, depth first.
std::vector<uint32_t> visible_rows(const Bvh& bvh, const std::unordered_set<uint32_t>& open) {
    std::vector<uint32_t> rows, stack{0};
    while (!stack.empty()) {
        const uint32_t n = stack.back();
        stack.pop_back();
        rows.push_back(n);
        const BvhNode& node = bvh.nodes[n];
        if (node.is_leaf() || !open.contains(n)) continue;
        stack.push_back(node.right());
        stack.push_back(node.left());
    }
    return rows;
}

void open_ancestors(const Bvh& bvh, uint32_t node, std::unordered_set<uint32_t>& open) {
    if (node >= bvh.parents.size()) return;
    for (uint32_t p = bvh.parents[node]; p != kInvalidId; p = bvh.parents[p]) open.insert(p);
}

void draw_row(ExplorerState& state, const Bvh& bvh, const BvhIndex& index, uint32_t n) {
    const BvhNode& node = bvh.nodes[n];
    const bool leaf = node.is_leaf();
    const bool open = !leaf && state.tree_open.contains(n);
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick |
                               ImGuiTreeNodeFlags_NoTreePushOnOpen | ImGuiTreeNodeFlags_SpanAvailWidth;
    if (leaf) flags |= ImGuiTreeNodeFlags_Leaf;
    if (n == state.selected_node) flags |= ImGuiTreeNodeFlags_Selected;
    const float indent = float(index.depth[n]) * kIndentPerLevel;
    if (indent > 0.0f) ImGui::Indent(indent);
    ImGui::PushID(int(n));
    ImGui::SetNextItemOpen(open);
    const bool now_open = ImGui::TreeNodeEx("node", flags, "node %u: %s, depth %u, %u prims", n,
                                            leaf ? "leaf" : "inner", index.depth[n], index.prims[n]);
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) state.selected_node = n;
    if (!leaf && now_open != open) {
        if (now_open)
            state.tree_open.insert(n);
        else
            state.tree_open.erase(n);
    }
    ImGui::PopID();
    if (indent > 0.0f) ImGui::Unindent(indent);
}

}  // namespace

void draw_tree_panel(ExplorerState& state) {
    if (!ImGui::Begin("Tree")) {
        ImGui::End();
        return;
    }
    if (!state.tree || state.tree->empty() || !state.tree_index) {
        ImGui::TextDisabled("no structure built");
        ImGui::End();
        return;
    }
    const Bvh& bvh = *state.tree;
    const BvhIndex& index = *state.tree_index;
    if (ImGui::SmallButton("Collapse all")) state.tree_open.clear();
    const bool reveal = state.reveal_selected && state.selected_node < bvh.nodes.size();
    if (reveal) open_ancestors(bvh, state.selected_node, state.tree_open);
    state.reveal_selected = false;
    const std::vector<uint32_t> rows = visible_rows(bvh, state.tree_open);
    ImGui::SameLine();
    ImGui::TextDisabled("%zu rows of %zu nodes", rows.size(), bvh.nodes.size());

    ImGui::BeginChild("rows", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
    const float row_height = ImGui::GetTextLineHeightWithSpacing();
    if (reveal) {
        for (size_t i = 0; i < rows.size(); ++i)
            if (rows[i] == state.selected_node) {
                ImGui::SetScrollY(std::max(0.0f, float(i) * row_height - ImGui::GetWindowHeight() * 0.5f));
                break;
            }
    }
    ImGuiListClipper clipper;
    clipper.Begin(int(rows.size()), row_height);
    while (clipper.Step())
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) draw_row(state, bvh, index, rows[size_t(i)]);
    clipper.End();
    ImGui::EndChild();
    ImGui::End();
}

}  // namespace accelscope
