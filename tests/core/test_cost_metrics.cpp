// The cost lab's metrics (core/cost/): the clipped area of a triangle in a box against analytic
// areas; EPO through the tree against brute force (every triangle against every node) for the
// binary BVH and BVH4/BVH8, and zero where no box reaches foreign triangles; Pearson and
// Spearman against known values; per-node visits summing to the counting observer's steps; the
// measured counts and the leaf count variability against a direct count; shadow rays.
#include <gtest/gtest.h>

#include <cmath>

#include "assets/procedural.h"
#include "core/accel/accel_build.h"
#include "core/accel/structure_kinds.h"
#include "core/bvh/build/build.h"
#include "core/cost/correlation.h"
#include "core/cost/cost_tree.h"
#include "core/cost/epo.h"
#include "core/cost/measured_cost.h"
#include "core/wide/collapse.h"

using namespace accelscope;

namespace {

Triangle tri(glm::vec3 a, glm::vec3 b, glm::vec3 c) { return Triangle{a, b, c}; }

void expect_same_epo(const CostTree& t, const Scene& s, const SahCost& cost, const char* what) {
    const EpoResult fast = compute_epo(t, s.triangles.data(), s.size(), cost);
    const EpoResult ref = compute_epo_brute_force(t, s.triangles.data(), s.size(), cost);
    ASSERT_EQ(fast.node.size(), t.size()) << what;
    EXPECT_GT(ref.total, 0.0) << what;
    EXPECT_NEAR(fast.total, ref.total, 1e-9 * ref.total) << what;
    size_t differ = 0;
    for (size_t n = 0; n < t.size(); ++n)
        differ += std::abs(fast.foreign_area[n] - ref.foreign_area[n]) >
                  1e-9 * std::max(1.0, ref.foreign_area[n]);
    EXPECT_EQ(differ, 0u) << what;
}

}  // namespace

TEST(CostMetrics, ClippedAreaMatchesAnalyticAreas) {
    const Triangle t = tri({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    EXPECT_NEAR(clipped_area(t, Aabb{{0, 0, 0}, {1, 1, 1}}), 0.5, 1e-12);
    EXPECT_NEAR(clipped_area(t, Aabb{{-1, -1, -1}, {2, 2, 2}}), 0.5, 1e-12);
    // x <= 0.5: the triangle minus its corner beyond x = 0.5 (legs 0.5).
    EXPECT_NEAR(clipped_area(t, Aabb{{0, 0, -1}, {0.5f, 1, 1}}), 0.375, 1e-12);
    // The square [0.25, 0.75]^2 under x + y <= 1: the square minus a right triangle of legs 0.5.
    EXPECT_NEAR(clipped_area(t, Aabb{{0.25f, 0.25f, -1}, {0.75f, 0.75f, 1}}), 0.125, 1e-12);
    EXPECT_EQ(clipped_area(t, Aabb{{2, 2, 2}, {3, 3, 3}}), 0.0);
    EXPECT_EQ(clipped_area(t, Aabb{{0, 0, 0.5f}, {1, 1, 1}}), 0.0);  // above its plane
    // A tilted triangle cut by z <= 0.5: the part below half its height, 3/4 of its area.
    const Triangle up = tri({0, 0, 0}, {2, 0, 0}, {1, 0, 1});
    EXPECT_NEAR(clipped_area(up, Aabb{{-5, -5, -5}, {5, 5, 0.5f}}), 0.75, 1e-12);
}

TEST(CostMetrics, EpoThroughTheTreeEqualsBruteForce) {
    const SahCost cost{1.0f, 1.5f};
    for (const Scene& s : {make_sphere(300), make_random_soup(400, 3)}) {
        const Bvh bvh = build_bvh(s, BvhBuildParams{});
        expect_same_epo(cost_tree_of(bvh), s, cost, "bvh");
        expect_same_epo(cost_tree_of(collapse_bvh<4>(bvh, s.triangles.data())), s, cost, "bvh4");
        expect_same_epo(cost_tree_of(collapse_bvh<8>(bvh, s.triangles.data())), s, cost, "bvh8");
    }
}

TEST(CostMetrics, EpoIsZeroWhereNoBoxReachesAForeignTriangle) {
    Scene s;
    s.triangles = {tri({0, 0, 0}, {1, 0, 1}, {0, 1, 0}), tri({5, 0, 0}, {6, 0, 0}, {5, 1, 0})};
    s.recompute_bounds();
    BvhBuildParams p;
    p.max_leaf = 1;
    const Bvh bvh = build_bvh(s, p);
    ASSERT_EQ(bvh.nodes.size(), 3u);
    const EpoResult r = compute_epo(cost_tree_of(bvh), s.triangles.data(), s.size(), SahCost{});
    EXPECT_EQ(r.total, 0.0);
    EXPECT_NEAR(r.scene_area, 0.5 * std::sqrt(2.0) + 0.5, 1e-6);
    // Overlapping: a third triangle crossing the first one's (not flat) box.
    s.triangles.push_back(tri({0.2f, 0.2f, -1}, {0.2f, 0.2f, 1}, {9, 0.2f, 0}));
    s.recompute_bounds();
    const Bvh three = build_bvh(s, p);
    const EpoResult r3 = compute_epo(cost_tree_of(three), s.triangles.data(), s.size(), SahCost{});
    EXPECT_GT(r3.total, 0.0);
}

TEST(CostMetrics, CorrelationsOfKnownSeries) {
    const std::vector<double> x = {1, 2, 3, 4, 5};
    const std::vector<double> twice = {2, 4, 6, 8, 10}, minus = {5, 4, 3, 2, 1},
                              cube = {1, 8, 27, 64, 125};
    EXPECT_NEAR(*pearson(x, twice), 1.0, 1e-12);
    EXPECT_NEAR(*pearson(x, minus), -1.0, 1e-12);
    EXPECT_NEAR(*spearman(x, cube), 1.0, 1e-12);
    EXPECT_LT(*pearson(x, cube), 0.99);
    EXPECT_GT(*pearson(x, cube), 0.9);
    // Ties share their mean rank: ranks 1, 2.5, 2.5, 4 against 1, 2, 3, 4.
    const std::vector<double> tied = {1, 2, 2, 3}, line = {1, 2, 3, 4};
    EXPECT_NEAR(*spearman(tied, line), 4.5 / std::sqrt(4.5 * 5.0), 1e-12);
    EXPECT_FALSE(pearson(x, std::vector<double>(5, 1.0)));
    // Equal up to rounding (one tree summed in two orders) is constant too.
    const std::vector<double> noise = {1.0, 1.0 + 2e-16, 1.0, 1.0 - 2e-16, 1.0};
    EXPECT_FALSE(pearson(x, noise));
    EXPECT_FALSE(spearman(x, noise));
    EXPECT_FALSE(pearson(std::vector<double>{1}, std::vector<double>{2}));
}

TEST(CostMetrics, MeasuredCountsVisitsAndLeafVariability) {
    const Scene s = make_sphere(2000);
    for (StructureKind kind : {StructureKind::Bvh, StructureKind::Kdtree, StructureKind::Bvh8}) {
        AccelBuildParams params;
        params.kind = kind;
        const Accel a = build_accel(s, params);
        const Traversal t = default_traversal(kind);
        for (RayDistribution d : {RayDistribution::Primary, RayDistribution::Diffuse,
                                  RayDistribution::Shadow, RayDistribution::Random}) {
            SCOPED_TRACE(std::string(structure_name(kind)) + " " + ray_distribution_name(d));
            const RayBatch batch = make_ray_batch(s, a, d, Camera::benchmark(s.bounds), 40, 25);
            ASSERT_FALSE(batch.rays.empty());
            EXPECT_EQ(batch.any_hit, d == RayDistribution::Shadow);
            const MeasuredCost m = measure_cost(a, t, s, batch, 1);
            // The direct count.
            double box = 0, prim = 0, steps = 0, leaves = 0, leaves2 = 0;
            size_t hits = 0;
            for (const Ray& r : batch.rays) {
                CountingObserver c;
                Hit h;
                hits += batch.any_hit ? intersect_any(a, t, s.triangles.data(), r, c)
                                      : intersect_closest(a, t, s.triangles.data(), r, h, c);
                box += double(c.box_tests), prim += double(c.prim_tests);
                steps += double(c.steps), leaves += double(c.leaves);
                leaves2 += double(c.leaves) * double(c.leaves);
            }
            const double n = double(batch.rays.size());
            EXPECT_DOUBLE_EQ(m.box_tests, box / n);
            EXPECT_DOUBLE_EQ(m.prim_tests, prim / n);
            EXPECT_DOUBLE_EQ(m.leaves, leaves / n);
            EXPECT_NEAR(m.leaf_stddev, std::sqrt(leaves2 / n - (leaves / n) * (leaves / n)), 1e-9);
            EXPECT_EQ(m.hits, hits);
            EXPECT_GT(m.seconds, 0.0);
            const std::vector<uint32_t> v =
                node_visits(a, t, s, batch, adapter_of(kind).node_table(a, 0, {})->size());
            double sum = 0;
            for (uint32_t x : v) sum += x;
            EXPECT_EQ(sum, steps) << "every node_enter lands on a node";
        }
    }
}

TEST(CostMetrics, ShadowRaysEndAtTheLight) {
    const Scene s = make_default_scene();
    AccelBuildParams params;
    const Accel a = build_accel(s, params);
    const RayBatch b =
        make_ray_batch(s, a, RayDistribution::Shadow, Camera::benchmark(s.bounds), 32, 20);
    ASSERT_FALSE(b.rays.empty());
    const glm::vec3 light = shadow_light(s.bounds);
    for (const Ray& r : b.rays) {
        EXPECT_NEAR(glm::length(r.origin + r.dir * r.tmax - light), 0.0f,
                    1e-4f * glm::length(s.bounds.extent()));
        EXPECT_NEAR(glm::length(r.dir), 1.0f, 1e-5f);
    }
}
