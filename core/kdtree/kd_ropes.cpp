#include "core/kdtree/kd_ropes.h"

namespace accelscope {

namespace {

using Ropes = std::array<uint32_t, 6>;

// Moves the rope for `face` of `box` down to the smallest node covering the face neighbourhood.
uint32_t push_down(const KdTree& t, uint32_t r, int face, const Aabb& box) {
    const int fa = face >> 1;
    const bool max_side = face & 1;
    while (r != kInvalidId && !t.nodes[r].is_leaf()) {
        const KdNode& n = t.nodes[r];
        const int a = int(n.axis());
        const float s = n.split();
        const uint32_t left = r + 1, right = n.right();
        if (a == fa) {
            // The neighbourhood is a thin slab just outside the face.
            const float x = max_side ? box.max[fa] : box.min[fa];
            if (max_side)
                r = s > x ? left : right;
            else
                r = s < x ? right : left;
        } else if (s <= box.min[a]) {
            r = right;
        } else if (s >= box.max[a]) {
            r = left;
        } else {
            break;  // the plane cuts the face: no smaller node contains all of it
        }
    }
    return r;
}

void rec(KdTree& t, uint32_t node, const Aabb& box, Ropes ropes) {
    for (int f = 0; f < 6; ++f) ropes[f] = push_down(t, ropes[f], f, box);
    t.voxels[node] = box;
    const KdNode n = t.nodes[node];
    if (n.is_leaf()) {
        t.ropes[node] = ropes;
        return;
    }
    const int a = int(n.axis());
    Aabb bl = box, br = box;
    bl.max[a] = n.split();
    br.min[a] = n.split();
    Ropes rl = ropes, rr = ropes;
    rl[2 * a + 1] = n.right();  // the sibling across the split plane
    rr[2 * a] = node + 1;
    rec(t, node + 1, bl, rl);
    rec(t, n.right(), br, rr);
}

}  // namespace

void build_ropes(KdTree& tree) {
    Ropes none;
    none.fill(kInvalidId);
    tree.ropes.assign(tree.nodes.size(), none);
    tree.voxels.assign(tree.nodes.size(), Aabb{});
    if (!tree.nodes.empty()) rec(tree, 0, tree.bounds, none);
}

}  // namespace accelscope
