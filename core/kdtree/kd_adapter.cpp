// The kd-tree's adapter: builds with Wald-Havran, reports KdStats, and gives the explorer its node
// table (voxels, split planes, references, the 8-byte node decoded bit by bit, HH11 Fig. 3.1(b)).
#include "core/kdtree/kd_adapter.h"

#include <cstdio>
#include <cstring>

#include "core/kdtree/kd_build.h"
#include "core/kdtree/kd_node_decode.h"
#include "core/kdtree/kd_queries.h"
#include "core/kdtree/kd_stats.h"
#include "core/text_format.h"

namespace accelscope {

namespace {

class KdNodeTable final : public NodeTable {
  public:
    KdNodeTable(std::shared_ptr<const KdTree> tree, const SahCost& cost)
        : tree_(std::move(tree)), index_(index_kd(*tree_)), cost_(cost) {
        total_ = kd_sah_cost(*tree_, cost);
        const KdTree& t = *tree_;
        overlay_.resize(t.nodes.size());
        for (uint32_t i = 0; i < t.nodes.size(); ++i) {
            const KdNode& n = t.nodes[i];
            Aabb box = index_.voxels[i];
            OverlayNode& o = overlay_[i];
            if (!n.is_leaf()) {
                // The split plane inside the voxel: the voxel flat on the split axis.
                box.min[int(n.axis())] = box.max[int(n.axis())] = n.split();
                o.set_children(i + 1, n.right());
            }
            o.bmin = box.min;
            o.bmax = box.max;
            o.id = i;
            o.depth = index_.depth[i];
            o.prims = index_.refs[i];
            o.sah = kd_sah_contribution(t, index_, i, cost);
        }
    }

    size_t size() const override { return tree_->nodes.size(); }
    const char* overlay_note() const override {
        return "kd-tree: inner nodes as split planes, leaves as voxels";
    }
    const char* count_word() const override { return "references"; }
    NodeChildren children(uint32_t n) const override {
        const KdNode& node = tree_->nodes[n];
        if (node.is_leaf()) return {};
        return {{n + 1, node.right()}, 2};  // the left child is the next node
    }
    uint32_t parent(uint32_t n) const override { return index_.parent[n]; }
    uint32_t depth(uint32_t n) const override { return index_.depth[n]; }
    Aabb box(uint32_t n) const override { return index_.voxels[n]; }
    std::optional<Aabb> split_plane(uint32_t n) const override {
        if (!has(n) || tree_->nodes[n].is_leaf()) return std::nullopt;
        return overlay_[n].is_leaf()
                   ? std::nullopt
                   : std::optional<Aabb>(Aabb{overlay_[n].bmin, overlay_[n].bmax});
    }
    std::string row_label(uint32_t n) const override {
        const KdNode& node = tree_->nodes[n];
        if (node.is_leaf())
            return format_text("node %u: leaf, depth %u, %u prims", n, index_.depth[n],
                               node.count());
        return format_text("node %u: split %c = %.4g, depth %u, %u refs", n, "xyz"[node.axis()],
                           double(node.split()), index_.depth[n], index_.refs[n]);
    }
    std::string report_line(uint32_t n) const override {
        return format_text("kd node %u: %s, depth %u, %u references, SAH contribution %.6f", n,
                           tree_->nodes[n].is_leaf() ? "leaf" : "inner", index_.depth[n],
                           index_.refs[n], kd_sah_contribution(*tree_, index_, n, cost_));
    }
    uint32_t pick(const Ray& ray, const Hit& hit) const override {
        return kd_leaf_at(*tree_, ray.origin + hit.t * ray.dir);
    }
    NodeDetails details(uint32_t n, const AccelBuildParams&, size_t max_prims) const override;

  private:
    std::shared_ptr<const KdTree> tree_;
    KdIndex index_;
    SahCost cost_;
    double total_ = 0.0;
};

NodeDetails KdNodeTable::details(uint32_t n, const AccelBuildParams&, size_t max_prims) const {
    const KdTree& tree = *tree_;
    const KdNode& node = tree.nodes[n];
    const Aabb& v = index_.voxels[n];
    NodeDetails d;
    d.title =
        format_text("node %u: %s, depth %u", n, node.is_leaf() ? "leaf" : "inner", index_.depth[n]);
    d.lines.push_back({format_text("voxel min  %.4g %.4g %.4g", v.min.x, v.min.y, v.min.z), {}});
    d.lines.push_back({format_text("voxel max  %.4g %.4g %.4g", v.max.x, v.max.y, v.max.z), {}});
    d.lines.push_back({format_text("surface area %.4g", double(v.area())), {}});
    if (node.is_leaf()) {
        d.has_prims = true;
        d.prim_count = node.count();
        const auto first = tree.prim_index.begin() + node.offset();
        d.prims.assign(first, first + std::min<size_t>(node.count(), max_prims));
    } else {
        d.lines.push_back({format_text("%u references in its subtree, split %c = %.6g",
                                       index_.refs[n], "xyz"[node.axis()], double(node.split())),
                           {}});
    }
    const double sah = kd_sah_contribution(tree, index_, n, cost_);
    d.lines.push_back({format_text("SAH contribution %.5f (%.2f%% of %.3f)", sah,
                                   total_ > 0.0 ? 100.0 * sah / total_ : 0.0, total_),
                       {}});
    d.links = {{"parent", index_.parent[n]},
               {"left", node.is_leaf() ? kInvalidId : n + 1},
               {"right", node.is_leaf() ? kInvalidId : node.right()}};
    d.memory_title = format_text("nodes[%u]: 8 bytes at offset %zu", n, size_t(n) * sizeof(KdNode));
    d.bytes.resize(sizeof(KdNode));
    std::memcpy(d.bytes.data(), &node, sizeof(KdNode));
    d.offset = size_t(n) * sizeof(KdNode);
    // Field by field (decode_kd_node): where the bits sit, what they mean, then the bits.
    for (const KdNodeField& f : decode_kd_node(node))
        d.fields.push_back({f.name, f.word, f.hi, f.lo, f.bits, f.meaning});
    return d;
}

class KdAdapter final : public StructureAdapter {
  public:
    std::span<const ParamSection> param_sections() const override { return kd_param_sections(); }
    void* settings(AccelBuildParams& p) const override { return &p.kd; }
    SahCost cost(const AccelBuildParams& p) const override { return p.kd.cost; }
    std::string title(const AccelBuildParams&) const override { return "kd-tree SAH"; }
    Accel build(const Scene& scene, const AccelBuildParams& p,
                const JobControl& job) const override {
        return Accel::of(build_kdtree(scene, p.kd, job));
    }
    // Measured: 526 bytes per triangle over `info` on a 1M-triangle sphere (events of three axes,
    // the split references, the tree); 800 for scenes with more straddling triangles.
    uint64_t build_bytes(size_t triangles, const AccelBuildParams&) const override {
        return uint64_t(triangles) * 800;
    }
    bool empty(const Accel& a) const override {
        const KdTree* t = a.get<KdTree>();
        return !t || t->empty();
    }
    std::string label(const AccelBuildParams&, const Accel&) const override {
        return "kdtree (SAH, Wald-Havran O(N log N))";
    }
    AccelStats stats(const Accel& a, const SahCost& cost) const override {
        const KdStats k = compute_kd_stats(*a.get<KdTree>(), cost);
        AccelStats s;
        s.kind = StructureKind::Kdtree;
        s.nodes = k.nodes;
        s.leaves = k.leaves;
        s.depth_max = k.depth_max;
        s.cost = k.sah_cost;
        s.memory_bytes = k.memory_bytes;
        s.fields = {
            {.key = "inner", .label = "inner nodes", .value = double(k.inner), .in_panel = false},
            {.key = "depth_avg",
             .label = "mean leaf depth",
             .value = k.depth_avg,
             .integer = false},
            {.key = "empty_leaves",
             .label = "empty leaves",
             .value = double(k.empty_leaves),
             .column = "empty",
             .column_tip = "kd-tree: leaves without primitives"},
            {.key = "references", .label = "references", .value = double(k.references)},
            {.key = "duplicated_refs",
             .label = "duplicated refs",
             .value = double(k.duplicated_refs),
             .column = "dup refs",
             .column_tip = "kd-tree: primitive references beyond one per primitive"},
            {.key = "ropes_bytes",
             .label = "ropes bytes",
             .value = double(k.ropes_bytes),
             .in_panel = false},
        };
        s.detail = k;
        return s;
    }
    std::shared_ptr<const NodeTable> node_table(const Accel& a, size_t,
                                                const SahCost& cost) const override {
        return std::make_shared<KdNodeTable>(a.share<KdTree>(), cost);
    }
    std::vector<GpuArray> gpu_arrays(const Accel& a) const override {
        const KdTree& t = *a.get<KdTree>();
        return {{"nodes", t.nodes.data(), t.nodes.size() * sizeof(KdNode)},
                {"prim_index", t.prim_index.data(), t.prim_index.size() * sizeof(uint32_t)},
                {"ropes", t.ropes.data(), t.ropes.size() * sizeof(t.ropes[0])},
                {"voxels", t.voxels.data(), t.voxels.size() * sizeof(Aabb)}};
    }
};

}  // namespace

const StructureAdapter& kd_adapter() {
    static const KdAdapter adapter;
    return adapter;
}

}  // namespace accelscope
