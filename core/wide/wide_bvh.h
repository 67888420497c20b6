#pragma once
// A wide BVH of 4 or 8 children per node (QBVH / MBVH; docs/algorithms.md section 7), made from a
// binary BVH by collapse.h: inner nodes hold their children's boxes as SoA lanes, leaves are runs
// of SoA triangle blocks. nodes[0] is the root; it is always an inner node.
#include <cstdint>

#include "core/accel/structure_kind.h"
#include "core/geometry/aabb.h"
#include "core/huge_page_allocator.h"
#include "core/wide/wide_layout.h"

namespace accelscope {

template <int W>
struct WideBvh {
    static constexpr int kWidth = W;
    BigArray<WideNode<W>> nodes;
    BigArray<TriBlock<W>> blocks;
    // The explorer's view (not read by the kernels): every leaf's child reference, in block order,
    // so leaf i has node id nodes.size() + i; and every node's parent id (kInvalidId: the root).
    BigArray<uint32_t> leaves;
    BigArray<uint32_t> parents;
    Aabb bounds;         // the root's box (the union of its lanes)
    uint32_t depth = 0;  // levels of inner nodes on the longest path (the root alone: 1)
    uint32_t prims = 0;  // triangles, each in exactly one block lane

    bool empty() const { return nodes.empty(); }
    size_t memory_bytes() const {
        return nodes.size() * sizeof(WideNode<W>) + blocks.size() * sizeof(TriBlock<W>);
    }
};

using Bvh4 = WideBvh<4>;
using Bvh8 = WideBvh<8>;

// The decoding of a child reference (wide_layout.h).
inline bool wide_is_leaf(uint32_t ref) { return ref != kWideEmpty && (ref & kWideLeafBit); }
inline uint32_t wide_first_block(uint32_t ref) { return ref & kWideFirstMask; }
inline uint32_t wide_block_count(uint32_t ref) {
    return ((ref & ~kWideLeafBit) >> kWideCountShift) + 1;
}
inline uint32_t wide_leaf_ref(uint32_t first_block, uint32_t blocks) {
    return kWideLeafBit | ((blocks - 1) << kWideCountShift) | first_block;
}

// The box of lane l of a node (the empty box for an unused lane).
template <int W>
Aabb wide_lane_box(const WideNode<W>& n, int l) {
    return Aabb{{n.bmin[0][l], n.bmin[1][l], n.bmin[2][l]},
                {n.bmax[0][l], n.bmax[1][l], n.bmax[2][l]}};
}

// Calls fn(prim) for the triangles of a leaf reference in block and lane order, until fn returns
// true; returns whether it did.
template <int W, class Fn>
bool for_each_leaf_prim(const WideBvh<W>& b, uint32_t leaf_ref, Fn&& fn) {
    const uint32_t first = wide_first_block(leaf_ref), last = first + wide_block_count(leaf_ref);
    for (uint32_t k = first; k < last; ++k)
        for (int l = 0; l < W; ++l)
            if (b.blocks[k].prim[l] != kWideEmpty && fn(b.blocks[k].prim[l])) return true;
    return false;
}

// The node id (explorer, observers) of a child reference: inner nodes are 0..nodes-1, leaf i is
// nodes + i (found by its first block, the leaves being in block order).
template <int W>
uint32_t wide_node_id(const WideBvh<W>& b, uint32_t ref);

template <>
struct StructureTraits<Bvh4> {
    static constexpr StructureKind kind = StructureKind::Bvh4;
};
template <>
struct StructureTraits<Bvh8> {
    static constexpr StructureKind kind = StructureKind::Bvh8;
};

}  // namespace accelscope
