#pragma once
// The node table the box overlay draws, for every structure kind: one entry per box with its
// depth, child links (for the subtree highlight), primitive count and SAH term.
//   BVH:     every node's box; entry i = node i.
//   kd-tree: an inner node's split plane (its voxel flattened onto the plane: a rectangle clipped
//            to the voxel), a leaf's voxel; entry i = node i (ALGORITHMS.md section 3).
//   grid:    the non-empty cells (ALGORITHMS.md section 2), all at depth 0 with no children, in
//            increasing cell index; id = the cell index, prims = its reference count.
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/bvh/bvh.h"
#include "core/cost/sah_cost.h"
#include "core/grid/grid.h"
#include "core/kdtree/kd_node.h"

namespace accelscope {

struct OverlayNode {
    glm::vec3 bmin{0.0f}, bmax{0.0f};
    uint32_t id = 0;  // the structure's node id (grid: cell index); increasing along the table
    uint32_t depth = 0;
    std::array<uint32_t, 2> child{kInvalidId, kInvalidId};  // table indices; kInvalidId: a leaf
    uint32_t prims = 0;  // primitives (kd: references) in the subtree; grid: the cell's references
    double sah = 0.0;    // the node's term of the structure's cost (ALGORITHMS.md section 1)

    bool is_leaf() const { return child[0] == kInvalidId; }
};

std::vector<OverlayNode> overlay_nodes(const Bvh& bvh, const SahCost& cost);
std::vector<OverlayNode> overlay_nodes(const KdTree& tree, const SahCost& cost);
// sah: the cell's term of the grid cost figure, (K_T + K_I * refs) * SA(cell) / SA(grid)
// (grid_stats.h).
std::vector<OverlayNode> overlay_nodes(const Grid& grid, const SahCost& cost);

}  // namespace accelscope
