#include "core/bvh/build/build_lbvh.h"

#include <algorithm>
#include <bit>

#include "core/geometry/morton.h"

namespace accelscope {

namespace {

constexpr size_t kGrain = 1 << 12;

// Length of the longest common prefix of keys i and j; -1 when j is outside [0, n) (Karras 2012,
// delta). Keys are unique, so two different keys always differ somewhere.
int common_prefix(std::span<const uint64_t> keys, int64_t i, int64_t j) {
    if (j < 0 || j >= int64_t(keys.size())) return -1;
    return std::countl_zero(keys[size_t(i)] ^ keys[size_t(j)]);
}

// The split axis of a node whose keys first differ in `bit`: a Morton bit names its axis (x is
// the highest of each triple); a split inside the id bits has none (-1).
int axis_of_bit(int bit) {
    if (bit < 32) return -1;
    const int code_bit = bit - 32;
    return 2 - code_bit % 3;
}

}  // namespace

std::vector<uint64_t> lbvh_keys(const BuildPrims& prims, const Executor& exec) {
    const size_t n = prims.size();
    const Aabb centroids = exec.reduce(
        size_t(0), n, kGrain, Aabb{},
        [&](size_t b, size_t e, Aabb acc) {
            for (size_t i = b; i < e; ++i) acc.grow(prims.centroid(i));
            return acc;
        },
        [](Aabb a, const Aabb& b) { return merge(a, b); });
    std::vector<uint64_t> keys(n);
    exec.for_range(0, n, kGrain, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i)
            keys[i] = uint64_t(morton30(prims.centroid(i), centroids)) << 32 | uint64_t(i);
    });
    exec.sort(keys.begin(), keys.end());
    return keys;
}

// Karras 2012, Figure 4: inner node i extends towards the neighbour it shares the longer prefix
// with (direction d); the far end j is found by an exponential then a binary search for keys
// sharing more than delta_min bits with i; the split is the last key sharing more than
// delta(i, j) bits with i, found by binary search.
RadixTree build_radix_tree(std::span<const uint64_t> keys, const Executor& exec) {
    const int64_t n = int64_t(keys.size());
    RadixTree t;
    if (n < 2) return t;
    const size_t inner = size_t(n - 1);
    t.first.resize(inner);
    t.last.resize(inner);
    t.left.resize(inner);
    t.right.resize(inner);
    t.split_bit.resize(inner);
    exec.for_range(0, inner, kGrain, [&](size_t b, size_t e) {
        for (size_t node = b; node < e; ++node) {
            const int64_t i = int64_t(node);
            const int d = common_prefix(keys, i, i + 1) > common_prefix(keys, i, i - 1) ? 1 : -1;
            const int delta_min = common_prefix(keys, i, i - d);
            int64_t l_max = 2;
            while (common_prefix(keys, i, i + l_max * d) > delta_min) l_max *= 2;
            int64_t l = 0;
            for (int64_t step = l_max / 2; step >= 1; step /= 2)
                if (common_prefix(keys, i, i + (l + step) * d) > delta_min) l += step;
            const int64_t j = i + l * d;
            const int delta_node = common_prefix(keys, i, j);
            int64_t s = 0;
            int64_t step = l;
            do {
                step = (step + 1) / 2;
                if (common_prefix(keys, i, i + (s + step) * d) > delta_node) s += step;
            } while (step > 1);
            const int64_t gamma = i + s * d + std::min(d, 0);
            const int64_t lo = std::min(i, j), hi = std::max(i, j);
            t.first[node] = uint32_t(lo);
            t.last[node] = uint32_t(hi);
            t.left[node] = uint32_t(gamma) | (lo == gamma ? RadixTree::kLeaf : 0u);
            t.right[node] = uint32_t(gamma + 1) | (hi == gamma + 1 ? RadixTree::kLeaf : 0u);
            t.split_bit[node] = uint8_t(63 - delta_node);
        }
    });
    return t;
}

Bvh build_lbvh(const BuildPrims& prims, const TopDownConfig& config, const Executor& exec,
               const JobControl& job) {
    if (prims.size() == 0) return Bvh{};
    const std::vector<uint64_t> keys = lbvh_keys(prims, exec);
    job.report(0.3);
    if (job.stopped()) return {};
    return build_lbvh_from_keys(prims, keys, config, exec, job);
}

Bvh build_lbvh_from_keys(const BuildPrims& prims, std::span<const uint64_t> keys,
                         const TopDownConfig& config, const Executor& exec, const JobControl& job) {
    Bvh bvh;
    const size_t n = prims.size();
    if (n == 0 || keys.size() != n) return bvh;
    const RadixTree tree = build_radix_tree(keys, exec);
    job.report(0.6);
    if (job.stopped()) return {};

    // Leaves cover runs of sorted keys, so prim_index is the sorted order itself.
    bvh.prim_index.resize(n);
    exec.for_range(0, n, kGrain, [&](size_t b, size_t e) {
        for (size_t k = b; k < e; ++k) bvh.prim_index[k] = uint32_t(keys[k]);
    });

    // Collapse and lay out in depth-first order with sibling pairs adjacent (as the top-down
    // builders do): a radix node becomes a leaf when it covers at most max_leaf keys or sits at
    // max_depth. Boxes are filled in afterwards.
    struct Item {
        uint32_t out;    // index in bvh.nodes
        uint32_t radix;  // inner node id, or key | kLeaf
        uint32_t depth;
    };
    auto range_of = [&](uint32_t r) -> std::pair<uint32_t, uint32_t> {
        if (r & RadixTree::kLeaf) return {r & ~RadixTree::kLeaf, r & ~RadixTree::kLeaf};
        return {tree.first[r], tree.last[r]};
    };
    BigArray<BvhNode>& nodes = bvh.nodes;
    nodes.reserve(2 * n - 1);
    nodes.emplace_back();
    std::vector<Item> stack{{0, n == 1 ? RadixTree::kLeaf : 0u, 0}};
    std::vector<int8_t> axis_hint;  // per output node: the Morton split axis, -1 when none
    axis_hint.push_back(-1);
    while (!stack.empty()) {
        const Item it = stack.back();
        stack.pop_back();
        const auto [lo, hi] = range_of(it.radix);
        const uint32_t count = hi - lo + 1;
        if ((it.radix & RadixTree::kLeaf) || count <= config.max_leaf ||
            it.depth >= config.max_depth) {
            nodes[it.out] = BvhNode::make_leaf(Aabb{}, lo, count);
            continue;
        }
        const uint32_t child = uint32_t(nodes.size());
        nodes[it.out] = BvhNode::make_inner(Aabb{}, child, 0);
        axis_hint[it.out] = int8_t(axis_of_bit(tree.split_bit[it.radix]));
        nodes.emplace_back();
        nodes.emplace_back();
        axis_hint.push_back(-1);
        axis_hint.push_back(-1);
        stack.push_back({child + 1, tree.right[it.radix], it.depth + 1});
        stack.push_back({child, tree.left[it.radix], it.depth + 1});
    }
    job.report(0.8);

    // Boxes: leaves from their primitives (in parallel), then every inner node from its
    // children, in reverse order (children come after their parent).
    exec.for_range(0, nodes.size(), kGrain, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            BvhNode& node = nodes[i];
            if (!node.is_leaf()) continue;
            Aabb box;
            for (uint32_t k = node.first; k < node.first + node.count(); ++k)
                box.grow(prims.boxes[bvh.prim_index[k]]);
            node = BvhNode::make_leaf(box, node.first, node.count());
        }
    });
    for (size_t i = nodes.size(); i-- > 0;) {
        BvhNode& node = nodes[i];
        if (node.is_leaf()) continue;
        const Aabb box = merge(nodes[node.left()].box(), nodes[node.right()].box());
        const int hint = axis_hint[i];
        node = BvhNode::make_inner(box, node.first,
                                   hint >= 0 ? uint32_t(hint) : uint32_t(box.longest_axis()));
    }
    bvh.compute_parents();
    job.report(1.0);
    return bvh;
}

}  // namespace accelscope
