// The wide BVH's adapter: the binary build of the BVH parameters (any builder, BHH13 and BHH15
// included), the collapse, the figures, and the node table: inner nodes 0..nodes-1, then the
// leaves, each node's box its lane in the parent (the root's the scene box).
#include "core/wide/wide_adapter.h"

#include <cstring>

#include "core/bvh/build/build.h"
#include "core/bvh/build/bvh_param_table.h"
#include "core/text_format.h"
#include "core/wide/collapse.h"
#include "core/wide/wide_stats.h"

namespace accelscope {

namespace {

template <int W>
class WideNodeTable final : public NodeTable {
  public:
    WideNodeTable(std::shared_ptr<const WideBvh<W>> b, const SahCost& cost)
        : b_(std::move(b)), cost_(cost) {
        const WideBvh<W>& b_ref = *b_;
        const size_t n = b_ref.nodes.size() + b_ref.leaves.size();
        boxes_.assign(n, Aabb{});
        depth_.assign(n, 0);
        prims_.assign(n, 0);
        if (n == 0) return;
        boxes_[0] = b_ref.bounds;
        for (uint32_t i = 0; i < b_ref.leaves.size(); ++i) {
            uint32_t count = 0;
            for_each_leaf_prim(b_ref, b_ref.leaves[i], [&](uint32_t) { return ++count, false; });
            prims_[b_ref.nodes.size() + i] = count;
        }
        // Parents precede their children among inner nodes; leaves come after every inner node.
        for (uint32_t i = 0; i < b_ref.nodes.size(); ++i) {
            const WideNode<W>& node = b_ref.nodes[i];
            for (int l = 0; l < W; ++l) {
                if (node.child[l] == kWideEmpty) continue;
                const uint32_t c = wide_node_id(b_ref, node.child[l]);
                boxes_[c] = wide_lane_box(node, l);
                depth_[c] = depth_[i] + 1;
            }
        }
        for (size_t i = b_ref.nodes.size(); i-- > 0;) {
            const NodeChildren ch = children(uint32_t(i));
            for (uint32_t k = 0; k < ch.count; ++k) prims_[i] += prims_[ch.id[k]];
        }
        const double root = boxes_[0].area();
        overlay_.resize(n);
        for (uint32_t i = 0; i < n; ++i) {
            OverlayNode& o = overlay_[i];
            o.bmin = boxes_[i].min;
            o.bmax = boxes_[i].max;
            o.id = i;
            o.depth = depth_[i];
            o.prims = prims_[i];
            o.sah = sah_term(i, root);
            const NodeChildren ch = children(i);
            for (uint32_t k = 0; k < ch.count; ++k) o.child[k] = ch.id[k];
        }
    }

    size_t size() const override { return boxes_.size(); }
    NodeChildren children(uint32_t n) const override {
        NodeChildren c;
        if (!is_inner(n)) return c;
        for (int l = 0; l < W; ++l)
            if (b_->nodes[n].child[l] != kWideEmpty)
                c.id[c.count++] = wide_node_id(*b_, b_->nodes[n].child[l]);
        return c;
    }
    uint32_t parent(uint32_t n) const override {
        return n < b_->parents.size() ? b_->parents[n] : kInvalidId;
    }
    uint32_t depth(uint32_t n) const override { return depth_[n]; }
    Aabb box(uint32_t n) const override { return boxes_[n]; }
    std::string row_label(uint32_t n) const override {
        return format_text("node %u: %s, depth %u, %u prims", n, is_inner(n) ? "inner" : "leaf",
                           depth_[n], prims_[n]);
    }
    std::string report_line(uint32_t n) const override {
        return format_text("node %u: %s, depth %u, %u prims, SAH term %.6f", n,
                           is_inner(n) ? "inner" : "leaf", depth_[n], prims_[n],
                           sah_term(n, boxes_[0].area()));
    }
    uint32_t pick(const Ray&, const Hit& hit) const override {
        for (uint32_t i = 0; i < b_->leaves.size(); ++i)
            if (for_each_leaf_prim(*b_, b_->leaves[i], [&](uint32_t p) { return p == hit.prim; }))
                return uint32_t(b_->nodes.size() + i);
        return kInvalidId;
    }
    NodeDetails details(uint32_t n, const AccelBuildParams&, size_t max_prims) const override;

  private:
    bool is_inner(uint32_t n) const { return n < b_->nodes.size(); }
    uint32_t blocks_of(uint32_t n) const {
        return is_inner(n) ? 0 : wide_block_count(b_->leaves[n - b_->nodes.size()]);
    }
    double sah_term(uint32_t n, double root) const {
        if (root <= 0.0) return 0.0;
        const double a = boxes_[n].area() / root;
        return is_inner(n) ? cost_.kt * a : cost_.ki * a * blocks_of(n);
    }

    std::shared_ptr<const WideBvh<W>> b_;
    SahCost cost_;
    std::vector<Aabb> boxes_;
    std::vector<uint32_t> depth_, prims_;
};

template <int W>
NodeDetails WideNodeTable<W>::details(uint32_t n, const AccelBuildParams&, size_t max_prims) const {
    const WideBvh<W>& b = *b_;
    NodeDetails d;
    const Aabb& box = boxes_[n];
    d.title = format_text("node %u: %s, depth %u", n, is_inner(n) ? "inner" : "leaf", depth_[n]);
    d.lines.push_back({format_text("min  %.4g %.4g %.4g", box.min.x, box.min.y, box.min.z), {}});
    d.lines.push_back({format_text("max  %.4g %.4g %.4g", box.max.x, box.max.y, box.max.z), {}});
    d.lines.push_back({format_text("surface area %.4g", double(box.area())), {}});
    d.lines.push_back({format_text("SAH term %.5f", sah_term(n, boxes_[0].area())),
                       "inner: K_T * SA / SA(root); leaf: K_I * blocks * SA / SA(root)"});
    const uint32_t parent_id = parent(n);
    d.links.push_back({"parent", parent_id});
    if (is_inner(n)) {
        const WideNode<W>& node = b.nodes[n];
        const NodeChildren ch = children(n);
        d.lines.push_back(
            {format_text("%u of %d lanes used, %u primitives below", ch.count, W, prims_[n]), {}});
        static constexpr const char* kLaneNames[] = {"lane 0", "lane 1", "lane 2", "lane 3",
                                                     "lane 4", "lane 5", "lane 6", "lane 7"};
        for (uint32_t k = 0; k < ch.count; ++k) d.links.push_back({kLaneNames[k], ch.id[k]});
        d.memory_title = format_text("nodes[%u]: %zu bytes at offset %zu", n, sizeof(node),
                                     size_t(n) * sizeof(node));
        d.bytes.resize(sizeof(node));
        std::memcpy(d.bytes.data(), &node, sizeof(node));
        d.offset = size_t(n) * sizeof(node);
        d.memory_notes = {
            format_text("bmin x, y, z: %d f32 lanes each, then bmax x, y, z", W),
            format_text("then child[%d] u32, pad[%d] u32 (pad[0]: used lanes)", W, W)};
        for (int l = 0; l < W; ++l) {
            const uint32_t ref = node.child[l];
            std::string what;
            if (ref == kWideEmpty)
                what = "empty (box +inf..-inf, never hit)";
            else if (wide_is_leaf(ref))
                what = format_text("leaf node %u: blocks %u..%u", wide_node_id(b, ref),
                                   wide_first_block(ref),
                                   wide_first_block(ref) + wide_block_count(ref) - 1);
            else
                what = format_text("inner node %u", ref);
            d.memory_lines.push_back(
                {format_text("lane %d: child 0x%08x = %s; min %.4g %.4g %.4g max %.4g %.4g %.4g", l,
                             ref, what.c_str(), node.bmin[0][l], node.bmin[1][l], node.bmin[2][l],
                             node.bmax[0][l], node.bmax[1][l], node.bmax[2][l]),
                 {}});
        }
        d.memory_lines.push_back({format_text("pad[0] 0x%02x: used lanes", node.pad[0]), {}});
    } else {
        const uint32_t ref = b.leaves[n - b.nodes.size()];
        d.has_prims = true;
        d.prim_count = prims_[n];
        for_each_leaf_prim(b, ref, [&](uint32_t p) {
            if (d.prims.size() >= max_prims) return true;
            d.prims.push_back(p);
            return false;
        });
        d.lines.push_back({format_text("%u triangles in %u blocks of %d lanes", prims_[n],
                                       wide_block_count(ref), W),
                           {}});
        const TriBlock<W>& blk = b.blocks[wide_first_block(ref)];
        d.memory_title = format_text(
            "blocks[%u]: %zu bytes at offset %zu (first of %u)", wide_first_block(ref), sizeof(blk),
            size_t(wide_first_block(ref)) * sizeof(blk), wide_block_count(ref));
        d.bytes.resize(sizeof(blk));
        std::memcpy(d.bytes.data(), &blk, sizeof(blk));
        d.offset = size_t(wide_first_block(ref)) * sizeof(blk);
        d.memory_notes = {format_text("v0 x, y, z, v1 x, y, z, v2 x, y, z: %d f32 lanes each", W),
                          format_text("then prim[%d] u32 (0xffffffff: empty lane)", W)};
        for (int l = 0; l < W; ++l)
            d.memory_lines.push_back(
                {blk.prim[l] == kWideEmpty
                     ? format_text("lane %d: empty", l)
                     : format_text("lane %d: triangle %u, v0 %.4g %.4g %.4g", l, blk.prim[l],
                                   blk.v[0][0][l], blk.v[0][1][l], blk.v[0][2][l]),
                 {}});
    }
    return d;
}

template <int W>
class WideAdapter final : public StructureAdapter {
  public:
    std::span<const ParamSection> param_sections() const override { return bvh_param_sections(); }
    void* settings(AccelBuildParams& p) const override { return &p.bvh; }
    SahCost cost(const AccelBuildParams& p) const override { return p.bvh.cost; }
    std::string title(const AccelBuildParams& p) const override {
        return format_text("BVH%d from %s", W, builder_name(p.bvh.builder));
    }
    Accel build(const Scene& scene, const AccelBuildParams& p,
                const JobControl& job) const override {
        const Bvh binary = build_bvh(scene, p.bvh, job);
        if (job.stopped() || binary.empty()) return Accel::of(WideBvh<W>{});
        return Accel::of(collapse_bvh<W>(binary, scene.triangles.data()));
    }
    uint64_t build_bytes(size_t triangles, const AccelBuildParams& p) const override {
        uint64_t per = builder_row(p.bvh.builder).peak_bytes_per_triangle;
        if (p.bvh.builder == BvhBuilder::InsertionOpt)
            per += builder_row(p.bvh.insertion_from).peak_bytes_per_triangle;
        // The binary tree stays alive while its wide copy is made: its nodes (about 2 per
        // triangle), the triangle blocks (at worst one per triangle, a tree of one-triangle
        // leaves; twice that while the array grows) and the collapse's per-node counts.
        return uint64_t(triangles) * (per + 2 * sizeof(BvhNode) + 2 * sizeof(TriBlock<W>) + 16);
    }
    bool empty(const Accel& a) const override {
        const WideBvh<W>* b = a.get<WideBvh<W>>();
        return !b || b->empty();
    }
    std::string label(const AccelBuildParams& p, const Accel&) const override {
        return format_text("bvh%d from %s", W, builder_name(p.bvh.builder));
    }
    AccelStats stats(const Accel& a, const SahCost& cost) const override {
        const WideStats w = compute_wide_stats(*a.get<WideBvh<W>>(), cost);
        AccelStats s;
        s.kind = StructureTraits<WideBvh<W>>::kind;
        s.nodes = w.inner + w.leaves;
        s.leaves = w.leaves;
        s.depth_max = w.depth;
        s.cost = w.sah_cost;
        s.memory_bytes = w.memory_bytes;
        s.fields = {{"inner", "inner nodes", double(w.inner)},
                    {"blocks", "triangle blocks", double(w.blocks)},
                    {"lane_fill", "child lanes used", w.lane_fill, false},
                    {"block_fill", "triangle lanes used", w.block_fill, false},
                    {"bytes_per_node", "bytes per inner node", w.bytes_per_node},
                    {"bytes_per_triangle", "bytes per triangle", w.bytes_per_triangle, false}};
        s.detail = w;
        return s;
    }
    std::shared_ptr<const NodeTable> node_table(const Accel& a, size_t,
                                                const SahCost& cost) const override {
        return std::make_shared<WideNodeTable<W>>(a.share<WideBvh<W>>(), cost);
    }
    std::vector<GpuArray> gpu_arrays(const Accel& a) const override {
        const WideBvh<W>& b = *a.get<WideBvh<W>>();
        return {{"nodes", b.nodes.data(), b.nodes.size() * sizeof(WideNode<W>)},
                {"blocks", b.blocks.data(), b.blocks.size() * sizeof(TriBlock<W>)}};
    }
};

}  // namespace

const StructureAdapter& bvh4_adapter() {
    static const WideAdapter<4> adapter;
    return adapter;
}

const StructureAdapter& bvh8_adapter() {
    static const WideAdapter<8> adapter;
    return adapter;
}

}  // namespace accelscope
