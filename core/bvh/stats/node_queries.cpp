#include "core/bvh/stats/node_queries.h"

#include <vector>

namespace accelscope {

std::vector<uint32_t> node_depths(const Bvh& bvh) {
    std::vector<uint32_t> depth(bvh.nodes.size(), 0);
    // Children are stored after their parent (first > parent index) by every builder, but do not
    // rely on it: walk from the root with an explicit stack.
    std::vector<uint32_t> stack;
    if (!bvh.nodes.empty()) stack.push_back(0);
    while (!stack.empty()) {
        const uint32_t n = stack.back();
        stack.pop_back();
        const BvhNode& node = bvh.nodes[n];
        if (node.is_leaf()) continue;
        for (uint32_t c : {node.left(), node.right()}) {
            depth[c] = depth[n] + 1;
            stack.push_back(c);
        }
    }
    return depth;
}

BvhIndex index_bvh(const Bvh& bvh, size_t triangles) {
    BvhIndex index;
    index.depth = node_depths(bvh);
    index.prim_leaf.assign(triangles, kInvalidId);
    for (uint32_t n = 0; n < bvh.nodes.size(); ++n) {
        const BvhNode& node = bvh.nodes[n];
        if (!node.is_leaf()) continue;
        for (uint32_t i = node.first; i < node.first + node.count(); ++i) {
            const uint32_t prim = bvh.prim_index[i];
            if (prim < triangles) index.prim_leaf[prim] = n;
        }
    }
    // Children before parents: the reversed pre-order.
    index.prims.assign(bvh.nodes.size(), 0);
    const std::vector<uint32_t> order = subtree_nodes(bvh, 0);
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const BvhNode& node = bvh.nodes[*it];
        index.prims[*it] =
            node.is_leaf() ? node.count() : index.prims[node.left()] + index.prims[node.right()];
    }
    return index;
}

double sah_contribution(const Bvh& bvh, uint32_t node, const SahCost& cost) {
    if (node >= bvh.nodes.size()) return 0.0;
    const BvhNode& n = bvh.nodes[node];
    const double root = bvh.nodes[0].box().area();
    // A degenerate root: sah_cost() charges only the root leaf's primitives.
    if (root <= 0.0) return node == 0 && n.is_leaf() ? double(cost.ki) * n.count() : 0.0;
    const double a = n.box().area();
    return (n.is_leaf() ? double(cost.ki) * a * n.count() : double(cost.kt) * a) / root;
}

std::vector<uint32_t> subtree_nodes(const Bvh& bvh, uint32_t node) {
    std::vector<uint32_t> out;
    if (node >= bvh.nodes.size()) return out;
    std::vector<uint32_t> stack{node};
    while (!stack.empty()) {
        const uint32_t n = stack.back();
        stack.pop_back();
        out.push_back(n);
        const BvhNode& b = bvh.nodes[n];
        if (b.is_leaf()) continue;
        stack.push_back(b.right());
        stack.push_back(b.left());
    }
    return out;
}

}  // namespace accelscope
