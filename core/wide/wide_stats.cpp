#include "core/wide/wide_stats.h"

#include <bit>

namespace accelscope {

template <int W>
WideStats compute_wide_stats(const WideBvh<W>& b, const SahCost& cost) {
    WideStats s;
    s.width = W;
    s.memory_bytes = b.memory_bytes();
    if (b.empty()) return s;
    s.inner = b.nodes.size();
    s.leaves = b.leaves.size();
    s.blocks = b.blocks.size();
    s.prims = b.prims;
    s.depth = b.depth;
    const double root = b.bounds.area();
    double inner_area = root, leaf_area = 0.0;
    uint64_t lanes = 0;
    for (const WideNode<W>& n : b.nodes) {
        lanes += uint64_t(std::popcount(n.pad[0]));
        for (int l = 0; l < W; ++l) {
            if (n.child[l] == kWideEmpty) continue;
            const double a = wide_lane_box(n, l).area();
            if (wide_is_leaf(n.child[l]))
                leaf_area += a * wide_block_count(n.child[l]);
            else
                inner_area += a;
        }
    }
    s.sah_cost = root > 0.0 ? (cost.kt * inner_area + cost.ki * leaf_area) / root
                            : cost.ki * double(s.blocks);
    s.lane_fill = double(lanes) / double(s.inner * W);
    s.block_fill = s.blocks ? double(s.prims) / double(s.blocks * W) : 0.0;
    s.bytes_per_node = double(sizeof(WideNode<W>));
    s.bytes_per_triangle = s.prims ? double(s.memory_bytes) / double(s.prims) : 0.0;
    return s;
}

template WideStats compute_wide_stats<4>(const Bvh4&, const SahCost&);
template WideStats compute_wide_stats<8>(const Bvh8&, const SahCost&);

}  // namespace accelscope
