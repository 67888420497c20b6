#include "core/kdtree/kd_stats.h"

#include <algorithm>

namespace accelscope {

namespace {

// Sum over the subtree of node with voxel v: K_T * SA for inner nodes, K_I * SA * |N| for leaves.
double cost_rec(const KdTree& t, uint32_t node, Aabb v, const SahCost& c) {
    double sum = 0.0;
    for (;;) {
        const KdNode& n = t.nodes[node];
        const double sa = double(v.area());
        if (n.is_leaf()) return sum + double(c.ki) * sa * double(n.count());
        sum += double(c.kt) * sa;
        Aabb left = v;
        left.max[n.axis()] = n.split();
        sum += cost_rec(t, node + 1, left, c);
        v.min[n.axis()] = n.split();
        node = n.right();
    }
}

void voxels_rec(const KdTree& t, uint32_t node, const Aabb& v, std::vector<Aabb>& out) {
    out[node] = v;
    const KdNode& n = t.nodes[node];
    if (n.is_leaf()) return;
    Aabb l = v, r = v;
    l.max[n.axis()] = n.split();
    r.min[n.axis()] = n.split();
    voxels_rec(t, node + 1, l, out);
    voxels_rec(t, n.right(), r, out);
}

}  // namespace

double kd_sah_cost(const KdTree& tree, const SahCost& cost) {
    if (tree.empty()) return 0.0;
    const double sa_root = tree.bounds.area();
    if (!(sa_root > 0.0)) return double(cost.ki) * double(tree.prim_index.size());
    return cost_rec(tree, 0, tree.bounds, cost) / sa_root;
}

std::vector<Aabb> kd_voxels(const KdTree& tree) {
    std::vector<Aabb> out(tree.nodes.size());
    if (!tree.empty()) voxels_rec(tree, 0, tree.bounds, out);
    return out;
}

KdStats compute_kd_stats(const KdTree& tree, const SahCost& cost) {
    KdStats s;
    if (tree.empty()) return s;
    s.nodes = tree.nodes.size();
    // Depths by a pre-order walk: the left child is node + 1, the right child is stored.
    std::vector<uint32_t> depth(tree.nodes.size(), 0);
    uint64_t depth_sum = 0;
    uint32_t max_prim = 0;
    for (uint32_t i = 0; i < tree.nodes.size(); ++i) {
        const KdNode& n = tree.nodes[i];
        if (n.is_leaf()) {
            ++s.leaves;
            s.empty_leaves += n.count() == 0;
            s.references += n.count();
            depth_sum += depth[i];
            s.depth_max = std::max(s.depth_max, depth[i]);
        } else {
            ++s.inner;
            depth[i + 1] = depth[i] + 1;
            depth[n.right()] = depth[i] + 1;
        }
    }
    for (uint32_t p : tree.prim_index) max_prim = std::max(max_prim, p);
    std::vector<uint8_t> used(tree.prim_index.empty() ? 0 : size_t(max_prim) + 1, 0);
    for (uint32_t p : tree.prim_index) used[p] = 1;
    for (uint8_t u : used) s.primitives += u;
    s.duplicated_refs = s.references - s.primitives;
    s.depth_avg = s.leaves ? double(depth_sum) / double(s.leaves) : 0.0;
    s.sah_cost = kd_sah_cost(tree, cost);
    s.memory_bytes = tree.memory_bytes();
    s.ropes_bytes = tree.ropes_bytes();
    return s;
}

}  // namespace accelscope
