// Tree view: the active BVH or kd-tree as a lazily expanded tree. Only open nodes' children become
// rows: the visible rows are flattened in depth-first order each frame and ImGuiListClipper draws
// just the ones on screen, so a tree of millions of nodes costs what its open part costs. A grid
// has no hierarchy (ALGORITHMS.md section 2): the view lists its non-empty cells instead.
#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

#include "ui/imgui_include.h"
#include "ui/panels.h"

namespace accelscope {

namespace {

// Narrower than ImGui's IndentSpacing: trees are 20-60 levels deep and each row names its depth.
constexpr float kIndentPerLevel = 8.0f;

// One kind's child links (kInvalidId, kInvalidId for a leaf), parents, depths and row labels.
struct TreeLinks {
    virtual ~TreeLinks() = default;
    virtual std::array<uint32_t, 2> children(uint32_t n) const = 0;
    virtual uint32_t parent(uint32_t n) const = 0;
    virtual uint32_t depth(uint32_t n) const = 0;
    virtual void label(uint32_t n, char* text, size_t size) const = 0;
};

// A tree and its lookups (both index.depth per node).
template <class Tree, class Index>
struct LinksOf : TreeLinks {
    const Tree& tree;
    const Index& index;
    LinksOf(const Tree& t, const Index& i) : tree(t), index(i) {}
    uint32_t depth(uint32_t n) const override { return index.depth[n]; }
};

struct BvhLinks final : LinksOf<Bvh, BvhIndex> {
    using LinksOf::LinksOf;
    std::array<uint32_t, 2> children(uint32_t n) const override {
        const BvhNode& node = tree.nodes[n];
        if (node.is_leaf()) return {kInvalidId, kInvalidId};
        return {node.left(), node.right()};
    }
    uint32_t parent(uint32_t n) const override {
        return n < tree.parents.size() ? tree.parents[n] : kInvalidId;
    }
    void label(uint32_t n, char* text, size_t size) const override {
        std::snprintf(text, size, "node %u: %s, depth %u, %u prims", n,
                      tree.nodes[n].is_leaf() ? "leaf" : "inner", index.depth[n], index.prims[n]);
    }
};

struct KdLinks final : LinksOf<KdTree, KdIndex> {
    using LinksOf::LinksOf;
    std::array<uint32_t, 2> children(uint32_t n) const override {
        const KdNode& node = tree.nodes[n];
        if (node.is_leaf()) return {kInvalidId, kInvalidId};
        return {n + 1, node.right()};  // ALGORITHMS.md section 3: the left child is the next node
    }
    uint32_t parent(uint32_t n) const override { return index.parent[n]; }
    void label(uint32_t n, char* text, size_t size) const override {
        const KdNode& node = tree.nodes[n];
        if (node.is_leaf())
            std::snprintf(text, size, "node %u: leaf, depth %u, %u prims", n, index.depth[n],
                          node.count());
        else
            std::snprintf(text, size, "node %u: split %c = %.4g, depth %u, %u refs", n,
                          "xyz"[node.axis()], double(node.split()), index.depth[n], index.refs[n]);
    }
};

// The rows shown: the root, and the children of every open inner node, depth first.
std::vector<uint32_t> visible_rows(const TreeLinks& t, const std::unordered_set<uint32_t>& open) {
    std::vector<uint32_t> rows, stack{0};
    while (!stack.empty()) {
        const uint32_t n = stack.back();
        stack.pop_back();
        rows.push_back(n);
        const std::array<uint32_t, 2> c = t.children(n);
        if (c[0] == kInvalidId || !open.contains(n)) continue;
        stack.push_back(c[1]);
        stack.push_back(c[0]);
    }
    return rows;
}

void open_ancestors(const TreeLinks& t, uint32_t node, std::unordered_set<uint32_t>& open) {
    for (uint32_t p = t.parent(node); p != kInvalidId; p = t.parent(p)) open.insert(p);
}

void draw_row(ExplorerState& state, const TreeLinks& t, uint32_t n) {
    const bool leaf = t.children(n)[0] == kInvalidId;
    const bool open = !leaf && state.tree_open.contains(n);
    ImGuiTreeNodeFlags flags =
        ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick |
        ImGuiTreeNodeFlags_NoTreePushOnOpen | ImGuiTreeNodeFlags_SpanAvailWidth;
    if (leaf) flags |= ImGuiTreeNodeFlags_Leaf;
    if (n == state.selected_node) flags |= ImGuiTreeNodeFlags_Selected;
    const float indent = float(t.depth(n)) * kIndentPerLevel;
    if (indent > 0.0f) ImGui::Indent(indent);
    ImGui::PushID(int(n));
    ImGui::SetNextItemOpen(open);
    char text[96];
    t.label(n, text, sizeof text);
    const bool now_open = ImGui::TreeNodeEx("node", flags, "%s", text);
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

// Scrolls the rows' child window so row `i` is in the middle.
void scroll_to_row(size_t i, float row_height) {
    ImGui::SetScrollY(std::max(0.0f, float(i) * row_height - ImGui::GetWindowHeight() * 0.5f));
}

void draw_tree(ExplorerState& state, const TreeLinks& t, size_t node_count) {
    if (ImGui::SmallButton("Collapse all")) state.tree_open.clear();
    const bool reveal = state.reveal_selected && state.selected_node < node_count;
    if (reveal) open_ancestors(t, state.selected_node, state.tree_open);
    state.reveal_selected = false;
    const std::vector<uint32_t> rows = visible_rows(t, state.tree_open);
    ImGui::SameLine();
    ImGui::TextDisabled("%zu rows of %zu nodes", rows.size(), node_count);

    ImGui::BeginChild("rows", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
    const float row_height = ImGui::GetTextLineHeightWithSpacing();
    if (reveal)
        if (const auto it = std::find(rows.begin(), rows.end(), state.selected_node);
            it != rows.end())
            scroll_to_row(size_t(it - rows.begin()), row_height);
    ImGuiListClipper clipper;
    clipper.Begin(int(rows.size()), row_height);
    while (clipper.Step())
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i)
            draw_row(state, t, rows[size_t(i)]);
    clipper.End();
    ImGui::EndChild();
}

// A grid: its non-empty cells, one selectable row each.
void draw_grid_cells(ExplorerState& state, const Grid& grid, const std::vector<uint32_t>& cells) {
    ImGui::TextWrapped(
        "A uniform grid has no hierarchy: its %zu non-empty cells of %llu (%ux%ux%u):",
        cells.size(), static_cast<unsigned long long>(grid.cell_count()), grid.res.x, grid.res.y,
        grid.res.z);
    const bool reveal = state.reveal_selected;
    state.reveal_selected = false;
    ImGui::BeginChild("cells", ImVec2(0, 0), false);
    const float row_height = ImGui::GetTextLineHeightWithSpacing();
    if (reveal)
        if (const auto it = std::lower_bound(cells.begin(), cells.end(), state.selected_node);
            it != cells.end() && *it == state.selected_node)
            scroll_to_row(size_t(it - cells.begin()), row_height);
    ImGuiListClipper clipper;
    clipper.Begin(int(cells.size()), row_height);
    while (clipper.Step())
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
            const uint32_t c = cells[size_t(i)];
            const glm::uvec3 xyz = grid.cell_coords(c);
            char text[96];
            std::snprintf(text, sizeof text, "cell %u (%u, %u, %u): %u refs", c, xyz.x, xyz.y,
                          xyz.z, grid.cell_ref_count(c));
            ImGui::PushID(int(c));
            if (ImGui::Selectable(text, c == state.selected_node)) state.selected_node = c;
            ImGui::PopID();
        }
    clipper.End();
    ImGui::EndChild();
}

}  // namespace

void draw_tree_panel(ExplorerState& state) {
    if (!ImGui::Begin("Tree")) {
        ImGui::End();
        return;
    }
    const Accel& a = state.accel;
    if (a.empty()) {
        ImGui::TextDisabled("no structure built");
    } else if (a.kind == StructureKind::Bvh && state.tree_index) {
        draw_tree(state, BvhLinks(*a.bvh, *state.tree_index), a.bvh->nodes.size());
    } else if (a.kind == StructureKind::Kdtree && state.kd_index) {
        draw_tree(state, KdLinks(*a.kd, *state.kd_index), a.kd->nodes.size());
    } else if (a.kind == StructureKind::Grid && state.grid_cells) {
        draw_grid_cells(state, *a.grid, *state.grid_cells);
    }
    ImGui::End();
}

}  // namespace accelscope
