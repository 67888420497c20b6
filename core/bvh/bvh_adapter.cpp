// The BVH's adapter: builds through the builder table, reports BvhStats, and gives the explorer
// its node table (boxes, depths, SAH terms, BHH13 inefficiency, the 32-byte node laid out).
#include "core/bvh/bvh_adapter.h"

#include <cstdio>
#include <cstring>

#include "core/bvh/build/build.h"
#include "core/bvh/build/builders.h"
#include "core/bvh/build/bvh_param_table.h"
#include "core/bvh/replay/insertion_replay.h"
#include "core/bvh/stats/bvh_stats.h"
#include "core/bvh/stats/node_queries.h"
#include "core/text_format.h"

namespace accelscope {

namespace {

class BvhNodeTable final : public NodeTable {
  public:
    BvhNodeTable(std::shared_ptr<const Bvh> bvh, size_t triangles, const SahCost& cost)
        : bvh_(std::move(bvh)), index_(index_bvh(*bvh_, triangles)), cost_(cost) {
        total_ = sah_cost(*bvh_, cost);
        overlay_.resize(bvh_->nodes.size());
        for (uint32_t i = 0; i < bvh_->nodes.size(); ++i) {
            const BvhNode& n = bvh_->nodes[i];
            OverlayNode& o = overlay_[i];
            o = OverlayNode{n.bmin,
                            n.bmax,
                            i,
                            index_.depth[i],
                            OverlayNode::no_children(),
                            index_.prims[i],
                            sah_contribution(*bvh_, i, cost)};
            if (!n.is_leaf()) o.set_children(n.left(), n.right());
        }
    }

    size_t size() const override { return bvh_->nodes.size(); }
    NodeChildren children(uint32_t n) const override {
        const BvhNode& node = bvh_->nodes[n];
        if (node.is_leaf()) return {};
        return {{node.left(), node.right()}, 2};
    }
    uint32_t parent(uint32_t n) const override {
        return n < bvh_->parents.size() ? bvh_->parents[n] : kInvalidId;
    }
    uint32_t depth(uint32_t n) const override { return index_.depth[n]; }
    Aabb box(uint32_t n) const override { return bvh_->nodes[n].box(); }
    std::string row_label(uint32_t n) const override {
        return format_text("node %u: %s, depth %u, %u prims", n,
                           bvh_->nodes[n].is_leaf() ? "leaf" : "inner", index_.depth[n],
                           index_.prims[n]);
    }
    std::string report_line(uint32_t n) const override {
        return format_text("node %u: %s, depth %u, %u prims, SAH contribution %.6f", n,
                           bvh_->nodes[n].is_leaf() ? "leaf" : "inner", index_.depth[n],
                           index_.prims[n], sah_contribution(*bvh_, n, cost_));
    }
    uint32_t pick(const Ray&, const Hit& hit) const override {
        return hit.prim < index_.prim_leaf.size() ? index_.prim_leaf[hit.prim] : kInvalidId;
    }
    NodeDetails details(uint32_t n, const AccelBuildParams& settings,
                        size_t max_prims) const override;

  private:
    std::shared_ptr<const Bvh> bvh_;
    BvhIndex index_;
    SahCost cost_;
    double total_ = 0.0;
};

NodeDetails BvhNodeTable::details(uint32_t n, const AccelBuildParams& settings,
                                  size_t max_prims) const {
    const Bvh& bvh = *bvh_;
    const BvhNode& node = bvh.nodes[n];
    NodeDetails d;
    d.title =
        format_text("node %u: %s, depth %u", n, node.is_leaf() ? "leaf" : "inner", index_.depth[n]);
    d.lines.push_back(
        {format_text("min  %.4g %.4g %.4g", node.bmin.x, node.bmin.y, node.bmin.z), {}});
    d.lines.push_back(
        {format_text("max  %.4g %.4g %.4g", node.bmax.x, node.bmax.y, node.bmax.z), {}});
    d.lines.push_back({format_text("surface area %.4g", double(node.box().area())), {}});
    if (node.is_leaf()) {
        d.has_prims = true;
        d.prim_count = node.count();
        const auto first = bvh.prim_index.begin() + node.first;
        d.prims.assign(first, first + std::min<size_t>(node.count(), max_prims));
    } else {
        d.lines.push_back({format_text("%u primitives in its subtree, split axis %c",
                                       index_.prims[n], "xyz?"[node.axis()]),
                           {}});
    }
    const double sah = sah_contribution(bvh, n, cost_);
    d.lines.push_back({format_text("SAH contribution %.5f (%.2f%% of %.3f)", sah,
                                   total_ > 0.0 ? 100.0 * sah / total_ : 0.0, total_),
                       {}});
    if (!node.is_leaf()) {
        // BHH13 inefficiency (docs/algorithms.md section 5 step 1); * marks the measure the
        // optimisation selects by.
        const InefficiencyMeasures m = inefficiency_measures(
            double(node.box().area()), double(bvh.nodes[node.left()].box().area()),
            double(bvh.nodes[node.right()].box().area()));
        const InsertionMeasure used = settings.bvh.insertion.measure;
        const auto mark = [&](InsertionMeasure which) { return used == which ? "* " : "  "; };
        const char* tip =
            "M_sum = SA(N) / mean SA(children), M_min = SA(N) / min SA(children), M_area = "
            "SA(N), M_comb = M_sum * M_min * M_area; * = the measure selected";
        d.lines.push_back({"inefficiency (BHH13):", tip});
        d.lines.push_back({format_text("%sM_sum  %.5g   %sM_min  %.5g", mark(InsertionMeasure::Sum),
                                       m.sum, mark(InsertionMeasure::Min), m.min),
                           tip});
        d.lines.push_back(
            {format_text("%sM_area %.5g   %sM_comb %.5g", mark(InsertionMeasure::Area), m.area,
                         mark(InsertionMeasure::Comb), m.comb),
             tip});
    }
    const uint32_t parent_id = parent(n);
    d.links = {{"parent", parent_id},
               {"sibling", n == 0 ? kInvalidId : Bvh::sibling(n)},
               {"left", node.is_leaf() ? kInvalidId : node.left()},
               {"right", node.is_leaf() ? kInvalidId : node.right()}};
    d.memory_title =
        format_text("nodes[%u]: 32 bytes at offset %zu", n, size_t(n) * sizeof(BvhNode));
    d.bytes.resize(sizeof(BvhNode));
    std::memcpy(d.bytes.data(), &node, sizeof(BvhNode));
    d.offset = size_t(n) * sizeof(BvhNode);
    d.memory_notes = {"row 1: bmin f32 x3, first u32", "row 2: bmax f32 x3, count_axis u32"};
    d.memory_lines.push_back({format_text("first      %u (%s)", node.first,
                                          node.is_leaf() ? "offset into prim_index" : "left child"),
                              {}});
    d.memory_lines.push_back({format_text("count_axis 0x%08x: count %u, axis %u", node.count_axis,
                                          node.count(), node.axis()),
                              {}});
    d.memory_lines.push_back(
        {format_text("parents[%u]: 0x%08x at offset %zu%s", n, parent_id,
                     size_t(n) * sizeof(uint32_t),
                     parent_id == kInvalidId ? " (the root has no parent)" : ""),
         {}});
    return d;
}

class BvhAdapter final : public StructureAdapter {
  public:
    std::span<const ParamSection> param_sections() const override { return bvh_param_sections(); }
    void* settings(AccelBuildParams& p) const override { return &p.bvh; }
    SahCost cost(const AccelBuildParams& p) const override { return p.bvh.cost; }
    std::string title(const AccelBuildParams& p) const override {
        return std::string("BVH ") + builder_name(p.bvh.builder);
    }
    Accel build(const Scene& scene, const AccelBuildParams& p,
                const JobControl& job) const override {
        return Accel::of(build_bvh(scene, p.bvh, job));
    }
    uint64_t build_bytes(size_t triangles, const AccelBuildParams& p) const override {
        uint64_t per = builder_row(p.bvh.builder).peak_bytes_per_triangle;
        if (p.bvh.builder == BvhBuilder::InsertionOpt)
            per += builder_row(p.bvh.insertion_from).peak_bytes_per_triangle;
        return uint64_t(triangles) * per;
    }
    bool empty(const Accel& a) const override {
        const Bvh* b = a.get<Bvh>();
        return !b || b->empty();
    }
    std::string label(const AccelBuildParams& p, const Accel&) const override {
        return std::string("bvh ") + builder_name(p.bvh.builder);
    }
    AccelStats stats(const Accel& a, const SahCost& cost) const override {
        return bvh_accel_stats(compute_stats(*a.get<Bvh>(), cost));
    }
    std::shared_ptr<const NodeTable> node_table(const Accel& a, size_t triangles,
                                                const SahCost& cost) const override {
        return std::make_shared<BvhNodeTable>(a.share<Bvh>(), triangles, cost);
    }
    std::vector<GpuArray> gpu_arrays(const Accel& a) const override {
        const Bvh& b = *a.get<Bvh>();
        return {{"nodes", b.nodes.data(), b.nodes.size() * sizeof(BvhNode)},
                {"parents", b.parents.data(), b.parents.size() * sizeof(uint32_t)},
                {"prim_index", b.prim_index.data(), b.prim_index.size() * sizeof(uint32_t)}};
    }
};

}  // namespace

AccelStats bvh_accel_stats(const BvhStats& b) {
    AccelStats s;
    s.kind = StructureKind::Bvh;
    s.nodes = b.nodes;
    s.leaves = b.leaves;
    s.depth_max = b.depth_max;
    s.cost = b.sah_cost;
    s.memory_bytes = b.memory_bytes;
    s.fields = {{"inner", "inner nodes", double(b.inner)},
                {"depth_avg", "mean leaf depth", b.depth_avg, false}};
    s.detail = b;
    return s;
}

const StructureAdapter& bvh_adapter() {
    static const BvhAdapter adapter;
    return adapter;
}

}  // namespace accelscope
