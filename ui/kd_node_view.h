#pragma once
// What the node inspector shows of a kd-tree node (ALGORITHMS.md section 3): its 8 bytes decoded
// field by field (core decode_kd_node), its voxel, depth, links and SAH term, and a leaf's
// primitive ids. Gathered here, drawn by the panel.
#include <array>
#include <cstdint>
#include <vector>

#include "core/cost/sah_cost.h"
#include "core/kdtree/kd_node_decode.h"
#include "core/kdtree/kd_queries.h"

namespace accelscope {

struct KdNodeView {
    uint32_t node = kInvalidId;
    KdNode raw;
    std::array<uint8_t, 8> bytes{};   // the node as laid out in memory
    std::vector<KdNodeField> fields;  // decode_kd_node(raw)
    Aabb voxel;
    uint32_t depth = 0;
    uint32_t parent = kInvalidId, left = kInvalidId, right = kInvalidId;
    bool leaf = false;
    uint32_t refs = 0;            // references in the subtree (a leaf: its primitive count)
    std::vector<uint32_t> prims;  // a leaf's primitive ids (scene triangles), at most max_prims
    double sah = 0.0;             // kd_sah_contribution
};

// Node `node` of `tree` (kInvalidId node in the view when it is out of range).
KdNodeView kd_node_view(const KdTree& tree, const KdIndex& index, uint32_t node,
                        const SahCost& cost, size_t max_prims);

}  // namespace accelscope
