#include "core/accel/overlay_nodes.h"

#include "core/bvh/stats/node_queries.h"
#include "core/grid/grid_queries.h"
#include "core/kdtree/kd_queries.h"

namespace accelscope {

std::vector<OverlayNode> overlay_nodes(const Bvh& bvh, const SahCost& cost) {
    const BvhIndex index = index_bvh(bvh, 0);
    std::vector<OverlayNode> out(bvh.nodes.size());
    for (uint32_t i = 0; i < bvh.nodes.size(); ++i) {
        const BvhNode& n = bvh.nodes[i];
        OverlayNode& o = out[i];
        o = OverlayNode{n.bmin,
                        n.bmax,
                        i,
                        index.depth[i],
                        {kInvalidId, kInvalidId},
                        index.prims[i],
                        sah_contribution(bvh, i, cost)};
        if (!n.is_leaf()) o.child = {n.left(), n.right()};
    }
    return out;
}

std::vector<OverlayNode> overlay_nodes(const KdTree& tree, const SahCost& cost) {
    const KdIndex index = index_kd(tree);
    std::vector<OverlayNode> out(tree.nodes.size());
    for (uint32_t i = 0; i < tree.nodes.size(); ++i) {
        const KdNode& n = tree.nodes[i];
        Aabb box = index.voxels[i];
        OverlayNode& o = out[i];
        if (!n.is_leaf()) {
            // The split plane inside the voxel: the voxel flat on the split axis.
            box.min[int(n.axis())] = box.max[int(n.axis())] = n.split();
            o.child = {i + 1, n.right()};
        }
        o.bmin = box.min;
        o.bmax = box.max;
        o.id = i;
        o.depth = index.depth[i];
        o.prims = index.refs[i];
        o.sah = kd_sah_contribution(tree, index, i, cost);
    }
    return out;
}

std::vector<OverlayNode> overlay_nodes(const Grid& grid, const SahCost& cost) {
    std::vector<OverlayNode> out;
    const double sa_grid = grid.bounds.area();
    for (const uint32_t c : nonempty_cells(grid)) {
        const uint32_t refs = grid.cell_ref_count(c);
        const Aabb box = grid.cell_box(c);
        OverlayNode o;
        o.bmin = box.min;
        o.bmax = box.max;
        o.id = c;
        o.prims = refs;
        const double term = double(cost.kt) + double(cost.ki) * refs;
        o.sah = sa_grid > 0.0 ? term * box.area() / sa_grid : term;
        out.push_back(o);
    }
    return out;
}

}  // namespace accelscope
