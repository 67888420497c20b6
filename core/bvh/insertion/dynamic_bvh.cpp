#include "core/bvh/insertion/dynamic_bvh.h"

#include <algorithm>
#include <span>

namespace accelscope {

uint32_t DynamicBvh::add_leaf(uint32_t prim, const Aabb& box) {
    DynNode d;
    d.box = box;
    d.prim = prim;
    nodes.push_back(d);
    return uint32_t(nodes.size() - 1);
}

uint32_t DynamicBvh::add_inner() {
    nodes.push_back(DynNode{});
    return uint32_t(nodes.size() - 1);
}

DynRemoval DynamicBvh::removal_plan(uint32_t n) const {
    const DynNode& d = nodes[n];
    const bool second_larger = nodes[d.child[1]].box.area() > nodes[d.child[0]].box.area();
    DynRemoval r;
    r.detached[0] = d.child[second_larger ? 1 : 0];
    r.detached[1] = d.child[second_larger ? 0 : 1];
    r.freed[0] = n;
    r.freed[1] = d.parent;
    return r;
}

std::vector<uint32_t> DynamicBvh::breadth_first() const {
    std::vector<uint32_t> order;
    if (root == kInvalidId) return order;
    order.reserve(nodes.size());
    order.push_back(root);
    for (size_t i = 0; i < order.size(); ++i) {
        const DynNode& d = nodes[order[i]];
        if (!d.is_leaf()) {
            order.push_back(d.child[0]);
            order.push_back(d.child[1]);
        }
    }
    return order;
}

void DynamicBvh::refit_all() {
    if (root == kInvalidId) return;
    // Children before parents: the breadth-first list in reverse.
    const std::vector<uint32_t> order = breadth_first();
    for (size_t i = order.size(); i-- > 0;) {
        DynNode& d = nodes[order[i]];
        if (!d.is_leaf()) d.box = merge(nodes[d.child[0]].box, nodes[d.child[1]].box);
    }
}

void DynamicBvh::relayout_depth_first(DynNodes& out) {
    if (root == kInvalidId) return;
    // One pass: a visited node gets the ids of its two children at once (adjacent, like the flat
    // Bvh), so every node is written when it is visited; one read of the old array per node.
    struct Item {
        uint32_t old, id, parent;
    };
    // out keeps nodes' capacity (appending after the swap reallocates nothing); a caller that
    // passes the same buffer each time pays the first touch of its pages only once.
    out.reserve(nodes.capacity());
    out.resize(nodes.size());
    std::vector<Item> stack{{root, 0, kInvalidId}};
    uint32_t next = 1;
    while (!stack.empty()) {
        const Item it = stack.back();
        stack.pop_back();
        DynNode d = nodes[it.old];
        d.parent = it.parent;
        if (!d.is_leaf()) {
            const uint32_t c0 = d.child[0], c1 = d.child[1];
            __builtin_prefetch(&nodes[c0]);
            __builtin_prefetch(&nodes[c1]);
            d.child[0] = next;
            d.child[1] = next + 1;
            stack.push_back({c1, next + 1, it.id});
            stack.push_back({c0, next, it.id});
            next += 2;
        }
        out[it.id] = d;
    }
    nodes.swap(out);
    root = 0;
}

double DynamicBvh::inner_area_sum() const {
    double s = 0.0;
    for (const DynNode& d : nodes)
        if (!d.is_leaf()) s += d.box.area();
    return s;
}

double DynamicBvh::cost(const SahCost& c) const {
    if (root == kInvalidId) return 0.0;
    double inner = 0.0, leaf = 0.0;
    for (const DynNode& d : nodes) {
        if (d.is_leaf())
            leaf += d.box.area();
        else
            inner += d.box.area();
    }
    const double ra = nodes[root].box.area();
    if (ra <= 0.0) return c.ki * double(leaf_count());
    return (c.kt * inner + c.ki * leaf) / ra;
}

namespace {

struct PrimItem {
    uint32_t prim;
    Aabb box;
};

// Object median on the longest centroid axis; total order for a deterministic result.
uint32_t median_partition(std::span<PrimItem> items) {
    Aabb cb;
    for (const PrimItem& it : items) cb.grow(it.box.center());
    const int axis = cb.longest_axis();
    const size_t mid = items.size() / 2;
    std::nth_element(items.begin(), items.begin() + mid, items.end(),
                     [axis](const PrimItem& a, const PrimItem& b) {
                         const float ca = a.box.min[axis] + a.box.max[axis];
                         const float cb2 = b.box.min[axis] + b.box.max[axis];
                         return ca < cb2 || (ca == cb2 && a.prim < b.prim);
                     });
    return uint32_t(mid);
}

// Subtree of one-primitive leaves over items (median splits); returns its root.
uint32_t build_median_subtree(DynamicBvh& t, std::span<PrimItem> items) {
    if (items.size() == 1) return t.add_leaf(items[0].prim, items[0].box);
    const uint32_t mid = median_partition(items);
    const uint32_t n = t.add_inner();
    const uint32_t l = build_median_subtree(t, items.subspan(0, mid));
    const uint32_t r = build_median_subtree(t, items.subspan(mid));
    DynNode& d = t.nodes[n];
    d.child[0] = l;
    d.child[1] = r;
    d.box = merge(t.nodes[l].box, t.nodes[r].box);
    t.nodes[l].parent = n;
    t.nodes[r].parent = n;
    return n;
}

}  // namespace

DynamicBvh DynamicBvh::from_bvh(const Bvh& bvh, const BuildPrims& prims) {
    DynamicBvh t;
    if (bvh.empty()) return t;
    t.nodes.reserve(2 * bvh.prim_index.size());
    std::vector<PrimItem> items;
    // (flat node, dynamic parent, which child slot)
    struct Task {
        uint32_t flat, parent, slot;
    };
    std::vector<Task> stack{{0, kInvalidId, 0}};
    while (!stack.empty()) {
        const Task task = stack.back();
        stack.pop_back();
        const BvhNode& n = bvh.nodes[task.flat];
        uint32_t id;
        if (n.is_leaf()) {
            items.clear();
            for (uint32_t k = 0; k < n.count(); ++k) {
                const uint32_t p = bvh.prim_index[n.first + k];
                items.push_back({p, prims.boxes[p]});
            }
            id = build_median_subtree(t, items);
        } else {
            id = t.add_inner();
            stack.push_back({n.right(), id, 1});
            stack.push_back({n.left(), id, 0});
        }
        t.nodes[id].parent = task.parent;
        if (task.parent == kInvalidId)
            t.root = id;
        else
            t.nodes[task.parent].child[task.slot] = id;
    }
    t.refit_all();  // inner boxes tight over the primitive boxes
    return t;
}

Bvh DynamicBvh::to_bvh(const SahCost& c, uint32_t max_leaf, uint32_t max_depth) const {
    Bvh out;
    if (root == kInvalidId) return out;
    max_leaf = std::max(1u, max_leaf);
    const size_t n = nodes.size();
    // Bottom-up, in one post-order walk (a node right after its children, whose figures are then
    // still in cache): primitive count, subtree cost (unnormalised SAH), height, and the collapse
    // decision (an inner node that becomes one leaf gets height 0; count 0 = not reached yet).
    struct Sub {
        double cost;
        uint32_t count = 0, height = 0;
    };
    std::vector<Sub> sub(n);
    {
        std::vector<uint32_t> stack{root};
        while (!stack.empty()) {
            const uint32_t id = stack.back();
            const DynNode& d = nodes[id];
            const double a = d.box.area();
            if (d.is_leaf()) {
                sub[id] = {c.ki * a, 1, 0};
                stack.pop_back();
                continue;
            }
            const uint32_t l = d.child[0], r = d.child[1];
            if (sub[l].count == 0 || sub[r].count == 0) {
                if (sub[r].count == 0) stack.push_back(r);
                if (sub[l].count == 0) stack.push_back(l);
                continue;
            }
            stack.pop_back();
            Sub& s = sub[id];
            s.count = sub[l].count + sub[r].count;
            s.cost = c.kt * a + sub[l].cost + sub[r].cost;
            s.height = 1 + std::max(sub[l].height, sub[r].height);
            const double leaf_cost = c.ki * a * s.count;
            if (s.count <= max_leaf && leaf_cost < s.cost) {
                s.cost = leaf_cost;
                s.height = 0;  // collapsed
            }
        }
    }
    // Height of an object-median tree over c primitives with leaves of at most max_leaf.
    auto median_height = [max_leaf](uint32_t cnt) {
        uint32_t h = 0;
        while (cnt > max_leaf) {
            cnt = (cnt + 1) / 2;
            ++h;
        }
        return h;
    };

    const uint32_t total = sub[root].count;
    out.prim_index.reserve(total);
    out.nodes.reserve(2 * size_t(total));
    std::vector<PrimItem> items;       // ranges of the pending median rebuilds
    std::vector<PrimItem> leaf_items;  // scratch of one collapsed leaf
    std::vector<uint32_t> st;          // gather's stack
    auto gather = [&](uint32_t subtree, std::vector<PrimItem>& dst) {
        st.assign(1, subtree);
        while (!st.empty()) {
            const DynNode& d = nodes[st.back()];
            st.pop_back();
            if (d.is_leaf()) {
                dst.push_back({d.prim, d.box});
            } else {
                st.push_back(d.child[1]);
                st.push_back(d.child[0]);
            }
        }
    };
    auto make_inner = [&](uint32_t o, const Aabb& box, const Aabb& a, const Aabb& b) {
        // Split axis: where the children's centres lie furthest apart; the lower child goes
        // left, which is what the axis-ordered traversals expect.
        const glm::vec3 d = glm::abs(b.center() - a.center());
        const uint32_t axis = (d.x >= d.y && d.x >= d.z) ? 0 : (d.y >= d.z ? 1 : 2);
        const bool swap = a.center()[axis] > b.center()[axis];
        const uint32_t left = uint32_t(out.nodes.size());
        out.nodes.resize(out.nodes.size() + 2);
        out.nodes[o] = BvhNode::make_inner(box, left, axis);
        return swap;
    };

    // Tasks: a dynamic subtree (dyn != kInvalidId) or a range of `items` rebuilt by medians.
    struct Task {
        uint32_t out, dyn, depth, begin, end;
    };
    std::vector<Task> stack{{0, root, 0, 0, 0}};
    out.nodes.resize(1);
    while (!stack.empty()) {
        const Task t = stack.back();
        stack.pop_back();
        if (t.dyn != kInvalidId) {
            const DynNode& d = nodes[t.dyn];
            if (d.is_leaf() || sub[t.dyn].height == 0) {  // a leaf, or collapsed
                const uint32_t first = uint32_t(out.prim_index.size());
                leaf_items.clear();
                gather(t.dyn, leaf_items);
                for (const PrimItem& it : leaf_items) out.prim_index.push_back(it.prim);
                out.nodes[t.out] = BvhNode::make_leaf(d.box, first, uint32_t(leaf_items.size()));
                continue;
            }
            const uint32_t l = d.child[0], r = d.child[1];
            bool rebuild = false;
            if (t.depth + sub[t.dyn].height > max_depth) {
                // Keep this node when both children can still be made to fit below it.
                for (uint32_t ch : {l, r})
                    if (t.depth + 1 + sub[ch].height > max_depth &&
                        t.depth + 1 + median_height(sub[ch].count) > max_depth)
                        rebuild = true;
            }
            if (!rebuild) {
                const bool swap = make_inner(t.out, d.box, nodes[l].box, nodes[r].box);
                const uint32_t left = out.nodes[t.out].first;
                const uint32_t a = swap ? r : l, b = swap ? l : r;
                stack.push_back({left + 1, b, t.depth + 1, 0, 0});
                stack.push_back({left, a, t.depth + 1, 0, 0});
                continue;
            }
            // Median rebuild of this subtree: its items go to the end of the scratch list, which
            // is only ever appended to while range tasks of it are pending.
            const uint32_t begin = uint32_t(items.size());
            gather(t.dyn, items);
            stack.push_back({t.out, kInvalidId, t.depth, begin, uint32_t(items.size())});
            continue;
        }
        std::span<PrimItem> range(items.data() + t.begin, t.end - t.begin);
        Aabb box;
        for (const PrimItem& it : range) box.grow(it.box);
        if (range.size() <= max_leaf) {
            const uint32_t first = uint32_t(out.prim_index.size());
            for (const PrimItem& it : range) out.prim_index.push_back(it.prim);
            out.nodes[t.out] = BvhNode::make_leaf(box, first, uint32_t(range.size()));
            continue;
        }
        const uint32_t mid = t.begin + median_partition(range);
        Aabb a, b;
        for (uint32_t i = t.begin; i < mid; ++i) a.grow(items[i].box);
        for (uint32_t i = mid; i < t.end; ++i) b.grow(items[i].box);
        const bool swap = make_inner(t.out, box, a, b);
        const uint32_t left = out.nodes[t.out].first;
        Task ta{left, kInvalidId, t.depth + 1, t.begin, mid};
        Task tb{left + 1, kInvalidId, t.depth + 1, mid, t.end};
        if (swap) {
            ta.begin = mid, ta.end = t.end;
            tb.begin = t.begin, tb.end = mid;
        }
        stack.push_back(tb);
        stack.push_back(ta);
    }
    out.compute_parents();
    return out;
}

}  // namespace accelscope
