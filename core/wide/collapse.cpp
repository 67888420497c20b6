// Greedy SAH-guided collapse (docs/algorithms.md section 7). Opening the child of largest area
// first is the rule of Wald et al. 2008 and Embree's BVH4/8 builders: the children a ray is most
// likely to enter are the ones whose box tests are worth sharing. Chosen over the optimal
// dynamic programme of Ylitie et al. 2017 because it runs in one pass (the whole build must stay
// within Embree's commit time) and keeps the binary builder's boxes, so every lane box is a box the
// scalar traversals test too.
#include "core/wide/collapse.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace accelscope {

namespace {

template <int W>
class Collapser {
  public:
    Collapser(const Bvh& bvh, const Triangle* tris) : bvh_(bvh), tris_(tris) {
        count_prims();
        out_.nodes.reserve(bvh.nodes.size() / 2 / (W - 1) + 2);
        out_.blocks.reserve(bvh.prim_index.size() / W + bvh.nodes.size() / 2 + 1);
    }

    WideBvh<W> run() {
        out_.bounds = bvh_.nodes[0].box();
        out_.prims = uint32_t(bvh_.prim_index.size());
        node_parent_.push_back(kInvalidId);
        out_.nodes.emplace_back();
        if (bvh_.nodes[0].is_leaf() || subtree_prims_[0] <= uint32_t(W))
            fill_node(0, {0u}, 1);  // the root stays an inner node, of one leaf lane
        else
            fill_node(0, {bvh_.nodes[0].left(), bvh_.nodes[0].right()}, 1);
        out_.parents.assign(node_parent_.begin(), node_parent_.end());
        out_.parents.insert(out_.parents.end(), leaf_parent_.begin(), leaf_parent_.end());
        return std::move(out_);
    }

  private:
    // Triangles under every binary node (children may precede their parent in optimised trees,
    // so by an explicit post-order rather than by index).
    void count_prims() {
        subtree_prims_.assign(bvh_.nodes.size(), 0);
        std::vector<uint32_t> order;
        order.reserve(bvh_.nodes.size());
        std::vector<uint32_t> todo{0};
        while (!todo.empty()) {
            const uint32_t n = todo.back();
            todo.pop_back();
            order.push_back(n);
            if (!bvh_.nodes[n].is_leaf()) {
                todo.push_back(bvh_.nodes[n].left());
                todo.push_back(bvh_.nodes[n].right());
            }
        }
        for (auto it = order.rbegin(); it != order.rend(); ++it) {
            const BvhNode& n = bvh_.nodes[*it];
            subtree_prims_[*it] =
                n.is_leaf() ? n.count() : subtree_prims_[n.left()] + subtree_prims_[n.right()];
        }
    }

    bool becomes_leaf(uint32_t n) const {
        return bvh_.nodes[n].is_leaf() || subtree_prims_[n] <= uint32_t(W);
    }

    // Wide node `w` gets the binary nodes `lanes`, after opening the largest inner ones.
    void fill_node(uint32_t w, std::vector<uint32_t> lanes, uint32_t depth) {
        out_.depth = std::max(out_.depth, depth);
        while (lanes.size() < size_t(W)) {
            int best = -1;
            float best_area = -1.0f;
            for (size_t i = 0; i < lanes.size(); ++i) {
                if (becomes_leaf(lanes[i])) continue;
                const float a = bvh_.nodes[lanes[i]].box().area();
                if (a > best_area) best_area = a, best = int(i);
            }
            if (best < 0) break;
            const BvhNode& open = bvh_.nodes[lanes[size_t(best)]];
            lanes[size_t(best)] = open.left();
            lanes.insert(lanes.begin() + best + 1, open.right());
        }
        std::vector<uint32_t> refs(lanes.size());
        std::vector<Aabb> boxes(lanes.size());
        for (size_t i = 0; i < lanes.size(); ++i) {
            boxes[i] = bvh_.nodes[lanes[i]].box();
            if (becomes_leaf(lanes[i])) {
                std::vector<uint32_t> prims;
                gather(lanes[i], prims);
                refs[i] = emit_prims(w, prims, depth);
            } else {
                refs[i] = new_node(w);
            }
        }
        set_lanes(w, refs, boxes);
        for (size_t i = 0; i < lanes.size(); ++i)
            if (!becomes_leaf(lanes[i])) {
                const BvhNode& b = bvh_.nodes[lanes[i]];
                fill_node(refs[i], {b.left(), b.right()}, depth + 1);
            }
    }

    uint32_t new_node(uint32_t parent) {
        out_.nodes.emplace_back();
        node_parent_.push_back(parent);
        return uint32_t(out_.nodes.size() - 1);
    }

    void set_lanes(uint32_t w, const std::vector<uint32_t>& refs, const std::vector<Aabb>& boxes) {
        WideNode<W>& node = out_.nodes[w];
        for (int l = 0; l < W; ++l) {
            const bool used = size_t(l) < refs.size();
            for (int a = 0; a < 3; ++a) {
                node.bmin[a][l] =
                    used ? boxes[size_t(l)].min[a] : std::numeric_limits<float>::infinity();
                node.bmax[a][l] =
                    used ? boxes[size_t(l)].max[a] : -std::numeric_limits<float>::infinity();
            }
            node.child[l] = used ? refs[size_t(l)] : kWideEmpty;
            node.pad[l] = 0;
        }
        node.pad[0] = (1u << refs.size()) - 1;  // the used lanes, which the kernels mask by
    }

    // The triangles of a binary subtree, leaves left to right.
    void gather(uint32_t n, std::vector<uint32_t>& prims) const {
        const BvhNode& node = bvh_.nodes[n];
        if (node.is_leaf()) {
            const uint32_t* ids = bvh_.prim_index.data() + node.first;
            prims.insert(prims.end(), ids, ids + node.count());
            return;
        }
        gather(node.left(), prims);
        gather(node.right(), prims);
    }

    // One leaf of these triangles; more than kWideMaxBlocks blocks (a --max-leaf beyond
    // 64 W) are split into up to W chunks under an inner node of their own.
    uint32_t emit_prims(uint32_t parent, const std::vector<uint32_t>& prims, uint32_t depth) {
        const size_t blocks = (prims.size() + W - 1) / W;
        if (blocks <= kWideMaxBlocks) return emit_leaf(parent, prims);
        const uint32_t w = new_node(parent);
        out_.depth = std::max(out_.depth, depth + 1);
        const size_t per = (prims.size() + W - 1) / W;
        std::vector<uint32_t> refs;
        std::vector<Aabb> boxes;
        for (size_t first = 0; first < prims.size(); first += per) {
            const std::vector<uint32_t> chunk(
                prims.begin() + long(first),
                prims.begin() + long(std::min(prims.size(), first + per)));
            Aabb box;
            for (uint32_t p : chunk) box.grow(tris_[p].bounds());
            boxes.push_back(box);
            refs.push_back(emit_prims(w, chunk, depth + 1));
        }
        set_lanes(w, refs, boxes);
        return w;
    }

    uint32_t emit_leaf(uint32_t parent, const std::vector<uint32_t>& prims) {
        const uint32_t first = uint32_t(out_.blocks.size());
        for (size_t b = 0; b < prims.size(); b += W) {
            TriBlock<W>& blk = out_.blocks.emplace_back();
            for (int l = 0; l < W; ++l) {
                const bool used = b + size_t(l) < prims.size();
                const uint32_t p = used ? prims[b + size_t(l)] : kWideEmpty;
                blk.prim[l] = p;
                for (int v = 0; v < 3; ++v) {
                    const glm::vec3 pos = !used    ? glm::vec3(0.0f)
                                          : v == 0 ? tris_[p].v0
                                          : v == 1 ? tris_[p].v1
                                                   : tris_[p].v2;
                    for (int a = 0; a < 3; ++a) blk.v[v][a][l] = pos[a];
                }
            }
        }
        const uint32_t ref = wide_leaf_ref(first, uint32_t(out_.blocks.size()) - first);
        out_.leaves.push_back(ref);
        leaf_parent_.push_back(parent);
        return ref;
    }

    const Bvh& bvh_;
    const Triangle* tris_;
    std::vector<uint32_t> subtree_prims_;
    std::vector<uint32_t> node_parent_, leaf_parent_;
    WideBvh<W> out_;
};

}  // namespace

template <int W>
WideBvh<W> collapse_bvh(const Bvh& bvh, const Triangle* tris) {
    if (bvh.empty()) return {};
    return Collapser<W>(bvh, tris).run();
}

template WideBvh<4> collapse_bvh<4>(const Bvh&, const Triangle*);
template WideBvh<8> collapse_bvh<8>(const Bvh&, const Triangle*);

}  // namespace accelscope
