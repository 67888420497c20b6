#include "ui/kd_node_view.h"

#include <algorithm>
#include <cstring>

namespace accelscope {

KdNodeView kd_node_view(const KdTree& tree, const KdIndex& index, uint32_t node,
                        const SahCost& cost, size_t max_prims) {
    KdNodeView v;
    if (node >= tree.nodes.size()) return v;
    v.node = node;
    v.raw = tree.nodes[node];
    std::memcpy(v.bytes.data(), &v.raw, sizeof(KdNode));
    v.fields = decode_kd_node(v.raw);
    v.voxel = index.voxels[node];
    v.depth = index.depth[node];
    v.parent = index.parent[node];
    v.leaf = v.raw.is_leaf();
    v.refs = index.refs[node];
    if (v.leaf) {
        const uint32_t n = std::min<uint32_t>(v.raw.count(), uint32_t(max_prims));
        v.prims.assign(tree.prim_index.begin() + v.raw.offset(),
                       tree.prim_index.begin() + v.raw.offset() + n);
    } else {
        v.left = node + 1;  // the left child is the next node (depth-first order)
        v.right = v.raw.right();
    }
    v.sah = kd_sah_contribution(tree, index, node, cost);
    return v;
}

}  // namespace accelscope
