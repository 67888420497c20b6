#pragma once
// Checks shared by the BHH13 / BHH15 tests: the invariants of a DynamicBvh, written apart from
// core, and an observer that runs them after every removal and insertion.
#include <gtest/gtest.h>

#include <vector>

#include "core/bvh/build/build_prims.h"
#include "core/bvh/insertion/dynamic_bvh.h"
#include "core/observer/events.h"

namespace accelscope::test {

// Walks the tree from the root: parent links consistent, leaf boxes equal to the primitive boxes,
// inner boxes exactly the union of the children (tight), no node or primitive reached twice.
// Returns the number of primitives reached (ADD_FAILURE on any violation).
// Leaves (one primitive each) of the subtree at n.
inline size_t subtree_leaves(const DynamicBvh& t, uint32_t n) {
    size_t c = 0;
    std::vector<uint32_t> st{n};
    while (!st.empty()) {
        const DynNode& d = t.nodes[st.back()];
        st.pop_back();
        if (d.is_leaf()) {
            ++c;
        } else {
            st.push_back(d.child[0]);
            st.push_back(d.child[1]);
        }
    }
    return c;
}

inline size_t check_dynamic_bvh(const DynamicBvh& t, const BuildPrims& prims) {
    if (t.root == kInvalidId) return 0;
    std::vector<uint8_t> seen_node(t.nodes.size(), 0), seen_prim(prims.size(), 0);
    size_t prims_reached = 0, bad = 0;
    if (t.nodes[t.root].parent != kInvalidId) ++bad;
    std::vector<uint32_t> stack{t.root};
    while (!stack.empty()) {
        const uint32_t i = stack.back();
        stack.pop_back();
        if (i >= t.nodes.size() || seen_node[i]++) {
            ADD_FAILURE() << "node " << i << " out of range or reached twice";
            return prims_reached;
        }
        const DynNode& n = t.nodes[i];
        if (n.is_leaf()) {
            if (n.prim >= prims.size() || seen_prim[n.prim]++) {
                ADD_FAILURE() << "leaf " << i << " primitive " << n.prim << " invalid or repeated";
                continue;
            }
            ++prims_reached;
            const Aabb& b = prims.boxes[n.prim];
            bad += !(b.min == n.box.min && b.max == n.box.max);
            continue;
        }
        if (n.child[1] == kInvalidId || n.prim != kInvalidId) {
            ADD_FAILURE() << "inner node " << i << " malformed";
            continue;
        }
        for (uint32_t c : n.child) {
            if (c >= t.nodes.size()) {
                ADD_FAILURE() << "child out of range";
                return prims_reached;
            }
            bad += t.nodes[c].parent != i;
            stack.push_back(c);
        }
        const Aabb u = merge(t.nodes[n.child[0]].box, t.nodes[n.child[1]].box);
        bad += !(u.min == n.box.min && u.max == n.box.max);
    }
    EXPECT_EQ(bad, 0u) << "parent links or boxes inconsistent";
    return prims_reached;
}

// After every node_removed the tree minus the two detached subtrees is valid; after every
// node_inserted the tree holds `expected` primitives again (BHH13: the second re-insertion;
// BHH15: one more primitive per insertion, counted by the caller through `expected`).
struct CheckingObserver : NullObserver {
    static constexpr bool kEnabled = true;
    static constexpr bool kLiveSteps = true;  // sees every BHH13 step live (optimize_insertion.h)
    const DynamicBvh* tree = nullptr;
    const BuildPrims* prims = nullptr;
    size_t expected = 0;       // primitives in the complete tree
    bool incremental = false;  // every insertion adds one primitive
    size_t removals = 0, insertions = 0, checks_failed = 0, pops = 0;
    size_t detached = 0;  // primitives of the removal's detached subtrees still out

    size_t subtree_prims(uint32_t n) const { return subtree_leaves(*tree, n); }
    void node_removed(uint32_t n) {
        ++removals;
        (void)n;
        // The removed node's children are detached: find them as the nodes without parent.
        detached = 0;
        for (uint32_t i = 0; i < tree->nodes.size(); ++i)
            if (tree->nodes[i].parent == kInvalidId && i != tree->root && !is_freed(i))
                detached += subtree_prims(i);
        const size_t reached = check_dynamic_bvh(*tree, *prims);
        checks_failed += reached + detached != expected;
    }
    bool is_freed(uint32_t i) const {
        const DynNode& d = tree->nodes[i];
        return d.is_leaf() && d.prim == kInvalidId;  // a cleared node (freed by the removal)
    }
    void node_inserted(uint32_t f, uint32_t) {
        ++insertions;
        if (incremental) ++expected;
        const size_t reached = check_dynamic_bvh(*tree, *prims);
        const size_t x = subtree_prims(tree->nodes[f].child[1]);
        if (!incremental) {
            detached -= std::min(detached, x);
            checks_failed += reached + detached != expected;
        } else {
            checks_failed += reached != expected;
        }
    }
    void candidate_popped(uint32_t, float) { ++pops; }
};

}  // namespace accelscope::test
