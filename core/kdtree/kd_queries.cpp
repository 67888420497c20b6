#include "core/kdtree/kd_queries.h"

#include "core/kdtree/kd_stats.h"

namespace accelscope {

KdIndex index_kd(const KdTree& tree) {
    KdIndex index;
    const size_t n = tree.nodes.size();
    index.voxels = tree.voxels.size() == n ? tree.voxels : kd_voxels(tree);
    index.depth.assign(n, 0);
    index.parent.assign(n, kInvalidId);
    index.refs.assign(n, 0);
    // Depth-first order: children follow their parent (left = node + 1, right stored), so one
    // forward pass sets depths and parents and one backward pass sums the references.
    for (uint32_t i = 0; i < n; ++i) {
        const KdNode& node = tree.nodes[i];
        if (node.is_leaf()) continue;
        for (const uint32_t c : {i + 1, node.right()}) {
            index.depth[c] = index.depth[i] + 1;
            index.parent[c] = i;
        }
    }
    for (size_t k = n; k-- > 0;) {
        const KdNode& node = tree.nodes[k];
        index.refs[k] =
            node.is_leaf() ? node.count() : index.refs[k + 1] + index.refs[node.right()];
    }
    return index;
}

double kd_sah_contribution(const KdTree& tree, const KdIndex& index, uint32_t node,
                           const SahCost& cost) {
    if (node >= tree.nodes.size()) return 0.0;
    const KdNode& n = tree.nodes[node];
    const double root = tree.bounds.area();
    // A flat scene box: kd_sah_cost() charges K_I per reference.
    if (!(root > 0.0)) return n.is_leaf() ? double(cost.ki) * n.count() : 0.0;
    const double a = index.voxels[node].area();
    return (n.is_leaf() ? double(cost.ki) * a * n.count() : double(cost.kt) * a) / root;
}

uint32_t kd_leaf_at(const KdTree& tree, const glm::vec3& p) {
    if (tree.empty()) return kInvalidId;
    uint32_t i = 0;
    while (!tree.nodes[i].is_leaf()) {
        const KdNode& n = tree.nodes[i];
        i = p[int(n.axis())] <= n.split() ? i + 1 : n.right();
    }
    return i;
}

}  // namespace accelscope
