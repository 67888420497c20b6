// The wide BVHs (docs/algorithms.md section 7): the collapse keeps every triangle exactly once
// and every box encloses what lies below it, for every binary builder; every SIMD kernel this
// machine runs (and the scalar reference) returns the binary stack traversal's nearest hit
// (same triangle, same t, same barycentrics) and the same any-hit answers on 100k random rays
// (single rays, streams and packets of 8 and 16),
// on rays with zero direction components and on rays through shared edges and vertices; on the
// bunny and Sponza (../shared) on primary and diffuse rays.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "assets/load_scene.h"
#include "assets/procedural.h"
#include "builder_lists.h"
#include "core/accel/structure_kinds.h"
#include "core/accel/traversals.h"
#include "core/bvh/build/build.h"
#include "core/bvh/stats/bvh_stats.h"
#include "core/bvh/traverse/traverse_stack.h"
#include "core/render/camera.h"
#include "core/render/ray_gen.h"
#include "core/simd/isa.h"
#include "core/wide/collapse.h"
#include "core/wide/simd/kernel_dispatch.h"
#include "core/wide/wide_stats.h"
#include "core/wide/wide_traverse.h"
#include "ray_sampling.h"
#include "shared_scenes.h"
#include "trace_check.h"

using namespace accelscope;

namespace {

// Restores automatic ISA selection when a test ends.
struct IsaScope {
    explicit IsaScope(Isa isa) { EXPECT_EQ(force_isa(isa), ""); }
    ~IsaScope() { force_isa(std::nullopt); }
};

std::vector<Isa> supported_isas() {
    std::vector<Isa> v;
    for (Isa i : {Isa::Scalar, Isa::Sse42, Isa::Avx2, Isa::Avx512})
        if (isa_supported(i)) v.push_back(i);
    return v;
}

uint32_t bits(float f) {
    uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

template <int W>
void check_collapse(const Scene& scene, const Bvh& bin, const WideBvh<W>& w,
                    const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_FALSE(w.empty());
    std::vector<int> seen(scene.size(), 0);
    size_t errors = 0;
    for (const TriBlock<W>& b : w.blocks)
        for (int l = 0; l < W; ++l) {
            const uint32_t p = b.prim[l];
            if (p == kWideEmpty) continue;
            ASSERT_LT(p, scene.size());
            ++seen[p];
            const Triangle& t = scene.triangles[p];
            const glm::vec3 v[3] = {t.v0, t.v1, t.v2};
            for (int k = 0; k < 3; ++k)
                for (int a = 0; a < 3; ++a) errors += b.v[k][a][l] != v[k][a];
        }
    for (size_t p = 0; p < seen.size(); ++p) ASSERT_EQ(seen[p], 1) << "triangle " << p;
    EXPECT_EQ(errors, 0u) << "block vertices differ from the scene's";
    EXPECT_EQ(w.prims, scene.size());
    // Every lane box encloses its child's lanes (inner) or its triangles (leaf).
    const auto inside = [](const Aabb& outer, const Aabb& inner) {
        for (int a = 0; a < 3; ++a)
            if (inner.min[a] < outer.min[a] || inner.max[a] > outer.max[a]) return false;
        return true;
    };
    const auto lane_box = [](const WideNode<W>& n, int l) { return wide_lane_box(n, l); };
    size_t outside = 0, bad_mask = 0;
    for (const WideNode<W>& n : w.nodes) {
        uint32_t mask = 0;
        for (int l = 0; l < W; ++l) {
            const uint32_t ref = n.child[l];
            if (ref == kWideEmpty) continue;
            mask |= 1u << l;
            const Aabb box = lane_box(n, l);
            if (!wide_is_leaf(ref)) {
                for (int k = 0; k < W; ++k)
                    if (w.nodes[ref].child[k] != kWideEmpty)
                        outside += !inside(box, lane_box(w.nodes[ref], k));
            } else {
                for (uint32_t k = 0; k < wide_block_count(ref); ++k)
                    for (int q = 0; q < W; ++q) {
                        const uint32_t p = w.blocks[wide_first_block(ref) + k].prim[q];
                        if (p != kWideEmpty) outside += !inside(box, scene.triangles[p].bounds());
                    }
            }
        }
        bad_mask += mask != n.pad[0];
    }
    EXPECT_EQ(outside, 0u);
    EXPECT_EQ(bad_mask, 0u);
    // Binary depth counts leaves as a level; a huge leaf's chunks add at most 6 (wide_order.h).
    EXPECT_LE(w.depth, compute_stats(bin, {}).depth_max + 6);
    const WideStats s = compute_wide_stats(w, {});
    EXPECT_GT(s.sah_cost, 0.0);
    EXPECT_GT(s.lane_fill, 1.0 / W);
}

// Every ray's closest hit (triangle, t, u, v bit for bit) and any-hit answer against the binary
// stack traversal's, for the SIMD path under each supported ISA and for the reference.
template <int W>
void check_hits(const Scene& scene, const Bvh& bin, const WideBvh<W>& w,
                const std::vector<Ray>& rays, const std::string& what) {
    const Triangle* tris = scene.triangles.data();
    std::vector<Hit> ref(rays.size());
    std::vector<char> ref_any(rays.size());
    for (size_t i = 0; i < rays.size(); ++i) {
        intersect_closest_stack(bin, tris, rays[i], ref[i]);
        NullObserver o;
        ref_any[i] = intersect_any_stack(bin, tris, rays[i], o);
    }
    size_t hits = 0;
    for (const Hit& h : ref) hits += h.valid();
    for (Isa isa : supported_isas()) {
        IsaScope scope(isa);
        SCOPED_TRACE(what + ", " + isa_name(isa) + " kernel " + wide_kernel_label(W, isa));
        size_t wrong = 0, wrong_any = 0, first = SIZE_MAX;
        for (size_t i = 0; i < rays.size(); ++i) {
            Hit h;
            intersect_closest_simd<W>(w, tris, rays[i], h);
            const bool same =
                h.prim == ref[i].prim && bits(h.t) == bits(ref[i].t) &&
                (!h.valid() || (bits(h.u) == bits(ref[i].u) && bits(h.v) == bits(ref[i].v)));
            if (!same) {
                ++wrong;
                first = std::min(first, i);
            }
            wrong_any += intersect_any_simd<W>(w, tris, rays[i]) != bool(ref_any[i]);
        }
        EXPECT_EQ(wrong, 0u) << "of " << rays.size() << " rays (" << hits << " hit); first at ray "
                             << first;
        EXPECT_EQ(wrong_any, 0u);
    }
    // The stream kernels (rays interleaved per thread) on the same rays.
    for (Isa isa : supported_isas()) {
        IsaScope scope(isa);
        SCOPED_TRACE(what + ", stream " + stream_kernel_label(W, isa));
        std::vector<Hit> hits(rays.size());
        intersect_closest_stream<W>(w, tris, rays.data(), hits.data(), rays.size());
        size_t wrong = 0;
        for (size_t i = 0; i < rays.size(); ++i)
            wrong += hits[i].prim != ref[i].prim || bits(hits[i].t) != bits(ref[i].t) ||
                     (hits[i].valid() &&
                      (bits(hits[i].u) != bits(ref[i].u) || bits(hits[i].v) != bits(ref[i].v)));
        EXPECT_EQ(wrong, 0u);
    }
    // The packet kernels (8 and 16 rays where this CPU has them) on the same rays in order.
    for (Isa isa : supported_isas())
        for (int rays_per_packet : {8, 16}) {
            IsaScope scope(isa);
            set_packet_size(rays_per_packet);
            SCOPED_TRACE(what + ", packets " + packet_kernel_label(W, isa, rays_per_packet));
            std::vector<Hit> hits(rays.size());
            intersect_closest_packets<W>(w, tris, rays.data(), hits.data(), rays.size());
            size_t wrong = 0, first = SIZE_MAX;
            for (size_t i = 0; i < rays.size(); ++i) {
                const Hit& h = hits[i];
                const bool same =
                    h.prim == ref[i].prim && bits(h.t) == bits(ref[i].t) &&
                    (!h.valid() || (bits(h.u) == bits(ref[i].u) && bits(h.v) == bits(ref[i].v)));
                if (!same && wrong++ == 0) first = i;
            }
            EXPECT_EQ(wrong, 0u) << "first at ray " << first;
            set_packet_size(8);
        }
    // The reference with an observer visits what the fast path visits: same hits again.
    size_t wrong = 0;
    for (size_t i = 0; i < rays.size(); i += 7) {
        Hit h;
        CountingObserver c;
        intersect_closest_wide<W>(w, tris, rays[i], h, c);
        wrong += h.prim != ref[i].prim || bits(h.t) != bits(ref[i].t);
    }
    EXPECT_EQ(wrong, 0u) << what << ": counted reference";
}

// Rays with zero direction components, and rays aimed exactly at vertices and edge midpoints.
std::vector<Ray> edge_case_rays(const Scene& scene, size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    const Aabb b = scene.bounds;
    const glm::vec3 lo = b.min - b.extent() * 0.25f, hi = b.max + b.extent() * 0.25f;
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    const auto point = [&] { return lo + (hi - lo) * glm::vec3(u01(rng), u01(rng), u01(rng)); };
    std::vector<Ray> rays;
    for (size_t i = 0; i < n; ++i) {
        Ray r;
        r.origin = point();
        if (i % 2 == 0) {  // axis-parallel or in a coordinate plane: zero components
            glm::vec3 d(0.0f);
            d[i / 2 % 3] = (i / 6) % 2 ? 1.0f : -1.0f;
            if (i % 4 == 0) d[(i / 2 + 1) % 3] = 0.5f;
            r.dir = d;
        } else {  // through a vertex or an edge midpoint
            const Triangle& t = scene.triangles[rng() % scene.size()];
            const glm::vec3 target = i % 3 == 0 ? t.v1 : (t.v0 + t.v2) * 0.5f;
            r.dir = target - r.origin;
        }
        rays.push_back(r);
    }
    return rays;
}

template <int W>
void check_scene(const Scene& scene, const std::string& name, BvhBuilder builder,
                 size_t random_rays) {
    BvhBuildParams p;
    p.builder = builder;
    const Bvh bin = build_bvh(scene, p);
    const WideBvh<W> w = collapse_bvh<W>(bin, scene.triangles.data());
    const std::string what = name + " " + builder_name(builder) + " bvh" + std::to_string(W);
    check_collapse(scene, bin, w, what);
    if (random_rays) {
        check_hits(scene, bin, w, test::random_rays(scene.bounds, random_rays, 7), what);
        check_hits(scene, bin, w, edge_case_rays(scene, random_rays / 10, 9), what + " edges");
    }
}

TEST(WideBvh, CollapseKeepsEveryTriangleOnceForEveryBuilder) {
    const Scene scene = make_teapot_in_stadium(3000);
    for (const BuilderRow& r : bvh_builders()) {
        if (!test::can_build_here(r)) continue;  // a GPU builder without its backend
        check_scene<4>(scene, "teapot-stadium", r.id, 0);
        check_scene<8>(scene, "teapot-stadium", r.id, 0);
    }
}

TEST(WideBvh, KernelsMatchTheScalarTraversalOnRandomRays) {
    for (const auto& [name, scene] :
         {std::pair{std::string("sphere"), make_sphere(20000)},
          std::pair{std::string("soup"), make_random_soup(20000, 3)},
          std::pair{std::string("teapot-stadium"), make_teapot_in_stadium(20000)}}) {
        check_scene<4>(scene, name, BvhBuilder::BinnedSah, 100000);
        check_scene<8>(scene, name, BvhBuilder::BinnedSah, 100000);
    }
}

TEST(WideBvh, KernelsMatchOnTreesOfOtherBuildersAndHugeLeaves) {
    const Scene scene = make_random_soup(4000, 5);
    for (BvhBuilder b : {BvhBuilder::MedianSpatial, BvhBuilder::InsertionOpt,
                         BvhBuilder::Incremental, BvhBuilder::Lbvh}) {
        check_scene<4>(scene, "soup", b, 20000);
        check_scene<8>(scene, "soup", b, 20000);
    }
    // A leaf of 2000 triangles is more than 64 blocks: split under inner nodes of its own.
    BvhBuildParams p;
    p.max_leaf = 2000;
    p.min_leaf = 2000;
    const Scene small = make_random_soup(2000, 8);
    const Bvh bin = build_bvh(small, p);
    ASSERT_EQ(bin.nodes.size(), 1u);
    const Bvh4 w4 = collapse_bvh<4>(bin, small.triangles.data());
    const Bvh8 w8 = collapse_bvh<8>(bin, small.triangles.data());
    check_collapse(small, bin, w4, "one leaf of 2000, bvh4");
    check_collapse(small, bin, w8, "one leaf of 2000, bvh8");
    EXPECT_GT(w4.nodes.size(), 1u);
    const std::vector<Ray> rays = test::random_rays(small.bounds, 5000, 3);
    check_hits(small, bin, w4, rays, "one leaf of 2000, bvh4");
    check_hits(small, bin, w8, rays, "one leaf of 2000, bvh8");
}

TEST(WideBvh, TinyAndEmptyScenes) {
    Scene one;
    one.add_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 0, 0);
    const Bvh bin = build_bvh(one, BvhBuildParams{});
    const Bvh8 w = collapse_bvh<8>(bin, one.triangles.data());
    ASSERT_EQ(w.nodes.size(), 1u);
    EXPECT_EQ(w.nodes[0].pad[0], 1u);
    Ray r;
    r.origin = {0.25f, 0.25f, -1.0f};
    r.dir = {0, 0, 1};
    for (Isa isa : supported_isas()) {
        IsaScope scope(isa);
        Hit h;
        EXPECT_TRUE(intersect_closest_simd<8>(w, one.triangles.data(), r, h)) << isa_name(isa);
        EXPECT_EQ(h.prim, 0u);
        EXPECT_FLOAT_EQ(h.t, 1.0f);
    }
    EXPECT_TRUE(collapse_bvh<4>(Bvh{}, nullptr).empty());
}

TEST(WideBvh, ForcingAnUnsupportedIsaIsRefused) {
    for (Isa isa : {Isa::Sse42, Isa::Avx2, Isa::Avx512}) {
        const std::string err = force_isa(isa);
        if (isa_supported(isa))
            EXPECT_EQ(err, "");
        else
            EXPECT_NE(err.find("not supported by this CPU"), std::string::npos) << err;
    }
    force_isa(std::nullopt);
    EXPECT_EQ(active_isa(), best_isa());
    EXPECT_EQ(parse_isa("avx2"), Isa::Avx2);
    EXPECT_FALSE(parse_isa("neon"));
    EXPECT_EQ(wide_kernel_label(8, Isa::Sse42), "scalar (sse4.2 has no 8-wide kernel)");
    EXPECT_EQ(wide_kernel_label(4, Isa::Avx512), "avx2 (avx512 runs the 4-wide kernel of avx2)");
}

TEST(WideBvh, TheKindsBuildThroughTheirAdapters) {
    const Scene scene = make_sphere(5000);
    for (StructureKind k : {StructureKind::Bvh4, StructureKind::Bvh8}) {
        AccelBuildParams p;
        p.kind = k;
        const Accel a = adapter_of(k).build(scene, p, {});
        ASSERT_FALSE(a.empty());
        const AccelStats s = adapter_of(k).stats(a, p.bvh.cost);
        EXPECT_GT(s.cost, 0.0);
        EXPECT_GT(s.memory_bytes, scene.size() * 36);
        const auto table = adapter_of(k).node_table(a, scene.size(), p.bvh.cost);
        // The root's subtree holds every triangle; a node's triangles are its children's.
        ASSERT_EQ(table->overlay()[0].prims, scene.size());
        for (uint32_t i = 0; i < table->size(); ++i) {
            const NodeChildren c = table->children(i);
            uint32_t sum = 0;
            for (uint32_t j = 0; j < c.count; ++j) {
                sum += table->overlay()[c.id[j]].prims;
                EXPECT_EQ(table->parent(c.id[j]), i);
            }
            if (c.count) {
                EXPECT_EQ(sum, table->overlay()[i].prims) << "node " << i;
            }
        }
        // Through the traversal table, the same hits as the binary BVH.
        const Accel bin = adapter_of(StructureKind::Bvh).build(scene, p, {});
        const std::vector<Ray> rays = test::random_rays(scene.bounds, 2000, 5);
        size_t wrong = 0;
        for (const Ray& r : rays)
            for (Traversal t : traversals_of(k)) {
                Hit a_hit, b_hit;
                intersect_closest(a, t, scene.triangles.data(), r, a_hit);
                intersect_closest(bin, Traversal::Stack, scene.triangles.data(), r, b_hit);
                wrong += a_hit.prim != b_hit.prim || a_hit.t != b_hit.t;
            }
        EXPECT_EQ(wrong, 0u) << structure_name(k);
    }
}

// fuzz_trace's finding of a scene 1e38 deep and 1e-9 wide: rays whose watertight shear
// constants are subnormal, tested in double by the scalar test, go to the kernels' fallback.
TEST(WideBvh, RaysWithSubnormalShearTakeTheScalarTest) {
    const LoadResult loaded = load_scene(std::string(ACCELSCOPE_SOURCE_DIR) +
                                         "/tests/assets/regressions/fuzz/trace/"
                                         "crash-3001aeee6b024e49783265ab21b9eb1dd2604685.off");
    ASSERT_TRUE(loaded.scene) << loaded.error;
    const Scene& scene = *loaded.scene;
    const Bvh bin = build_bvh(scene, BvhBuildParams{});
    std::vector<Ray> rays;
    uint32_t state = 500;
    for (int k = 0; k < 4000; ++k) rays.push_back(test::trace_check_ray(scene.bounds, state));
    std::erase_if(rays, [](const Ray& r) {
        return !std::isfinite(r.dir.x + r.dir.y + r.dir.z + r.origin.x + r.origin.y + r.origin.z);
    });
    size_t precise = 0;
    for (const Ray& r : rays) precise += WatertightRay(r).precise;
    EXPECT_GT(precise, 0u);
    check_hits(scene, bin, collapse_bvh<4>(bin, scene.triangles.data()), rays, "subnormal bvh4");
    check_hits(scene, bin, collapse_bvh<8>(bin, scene.triangles.data()), rays, "subnormal bvh8");
}

template <int W>
void check_shared(const char* path, const char* name) {
    const auto file = test::shared_scene(path);
    ACCELSCOPE_REQUIRE_SHARED_SCENE(file);
    const LoadResult loaded = load_scene(file.string());
    ASSERT_TRUE(loaded.scene) << loaded.error;
    const Scene& scene = *loaded.scene;
    const Bvh bin = build_bvh(scene, BvhBuildParams{});
    const WideBvh<W> w = collapse_bvh<W>(bin, scene.triangles.data());
    const std::vector<Ray> primary = make_primary_rays(Camera::benchmark(scene.bounds), 320, 200);
    check_hits(scene, bin, w, primary, std::string(name) + " primary");
    check_hits(scene, bin, w, make_diffuse_rays(scene, bin, primary),
               std::string(name) + " diffuse");
}

TEST(WideBvhShared, BunnyPrimaryAndDiffuse) {
    check_shared<4>("scanned/stanford-bunny.obj", "bunny");
    check_shared<8>("scanned/stanford-bunny.obj", "bunny");
}

TEST(WideBvhShared, SponzaPrimaryAndDiffuse) {
    check_shared<4>("architectural/dabrovic-sponza/sponza.obj", "sponza");
    check_shared<8>("architectural/dabrovic-sponza/sponza.obj", "sponza");
}

}  // namespace
