#include "core/bvh/stats/bvh_stats.h"

#include <algorithm>

namespace accelscope {

double sah_cost(const Bvh& bvh, const SahCost& cost) {
    if (bvh.empty()) return 0.0;
    double inner = 0.0, leaf = 0.0;
    for (const BvhNode& n : bvh.nodes) {
        const double a = n.box().area();
        if (n.is_leaf())
            leaf += a * n.count();
        else
            inner += a;
    }
    const double root = bvh.nodes[0].box().area();
    if (root <= 0.0) return cost.ki * double(bvh.nodes[0].is_leaf() ? bvh.nodes[0].count() : 0);
    return (cost.kt * inner + cost.ki * leaf) / root;
}

BvhStats compute_stats(const Bvh& bvh, const SahCost& cost) {
    BvhStats s;
    s.memory_bytes = bvh.memory_bytes();
    if (bvh.empty()) return s;
    s.nodes = bvh.nodes.size();
    s.sah_cost = sah_cost(bvh, cost);
    // Depths by one pass in index order: builders place every child after its parent.
    std::vector<uint32_t> depth(bvh.nodes.size(), 0);
    double depth_sum = 0.0;
    for (uint32_t i = 0; i < bvh.nodes.size(); ++i) {
        if (i > 0) depth[i] = depth[bvh.parents[i]] + 1;
        const BvhNode& n = bvh.nodes[i];
        s.depth_max = std::max(s.depth_max, depth[i]);
        if (n.is_leaf()) {
            ++s.leaves;
            s.primitives += n.count();
            depth_sum += depth[i];
            if (s.leaf_size_hist.size() <= n.count()) s.leaf_size_hist.resize(n.count() + 1, 0);
            ++s.leaf_size_hist[n.count()];
        } else {
            ++s.inner;
        }
    }
    s.depth_avg = s.leaves ? depth_sum / double(s.leaves) : 0.0;
    return s;
}

}  // namespace accelscope
