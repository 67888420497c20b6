// The cost lab's node-by-node shares and sweeps across kinds (core/cost/node_shares.h, sweep.h):
// a binary BVH's measured cost from the shares equals the counting observer's totals (inner
// visits times K_T plus triangle tests times K_I), shares sum to one and the predicted sum is the
// tree's SAH cost; every random line enters the root; parameters go to the kinds that use them;
// the best setting across kinds is the least time of all, by the GPU clock when a GPU timer
// ranks them; pooled correlations are those of every kind's settings together.
#include <gtest/gtest.h>

#include <cmath>

#include "assets/procedural.h"
#include "core/accel/accel_build.h"
#include "core/accel/structure_kinds.h"
#include "core/cost/correlation.h"
#include "core/cost/node_shares.h"
#include "core/cost/sweep.h"

using namespace accelscope;

namespace {

SweepParam param(std::string kind, std::string name, double lo, double hi, uint32_t steps) {
    SweepParam p;
    p.kind = std::move(kind);
    p.name = std::move(name);
    p.lo = lo;
    p.hi = hi;
    p.steps = steps;
    return p;
}

AccelBuildParams base_of(StructureKind k) {
    AccelBuildParams p;
    p.kind = k;
    return p;
}

}  // namespace

TEST(CostSweep, NodeSharesOfABvhMatchTheCountingObserver) {
    const Scene s = make_sphere(3000);
    const Accel a = build_accel(s, base_of(StructureKind::Bvh));
    const SahCost cost{1.5f, 2.0f};
    const auto table = adapter_of(StructureKind::Bvh).node_table(a, s.size(), cost);
    for (RayDistribution d : {RayDistribution::Primary, RayDistribution::Random}) {
        SCOPED_TRACE(ray_distribution_name(d));
        const RayBatch batch = make_ray_batch(s, a, d, Camera::benchmark(s.bounds), 48, 30);
        const MeasuredCost m = measure_cost(a, Traversal::Stack, s, batch, 1);
        const std::vector<uint32_t> v = node_visits(a, Traversal::Stack, s, batch, table->size());
        const std::vector<double> visits(v.begin(), v.end());
        const NodeShares n = node_shares(*table, visits, {}, batch.rays.size(), cost);
        ASSERT_EQ(n.nodes.size(), table->size());
        // A BVH leaf entered tests each of its triangles once: the measured terms are K_T per
        // inner visit and K_I per triangle test.
        const double expected = cost.kt * (m.steps - m.leaves) + cost.ki * m.prim_tests;
        EXPECT_NEAR(n.measured_cost, expected, 1e-9 * expected);
        EXPECT_NEAR(n.predicted_cost, compute_accel_stats(a, cost).cost, 1e-9 * n.predicted_cost);
        double sah = 0, measured = 0;
        for (const NodeShare& x : n.nodes) sah += x.sah, measured += x.measured;
        EXPECT_NEAR(sah, 1.0, 1e-9);
        EXPECT_NEAR(measured, 1.0, 1e-9);
        EXPECT_FALSE(n.has_epo);
        ASSERT_TRUE(n.sah_pearson);
        if (d == RayDistribution::Random) {
            // The root (whose box is the scene's) is entered by exactly the rays that meet the
            // scene box (a slab test here), which is at least the half aimed into it.
            size_t meet = 0;
            for (const Ray& r : batch.rays) {
                float t0 = r.tmin, t1 = r.tmax;
                for (int k = 0; k < 3; ++k) {
                    const float inv = 1.0f / r.dir[k];
                    float a = (s.bounds.min[k] - r.origin[k]) * inv,
                          b = (s.bounds.max[k] - r.origin[k]) * inv;
                    if (a > b) std::swap(a, b);
                    t0 = std::max(t0, a);
                    t1 = std::min(t1, b);
                }
                meet += t0 <= t1;
            }
            EXPECT_EQ(n.nodes[0].id, table->root());
            EXPECT_NEAR(double(n.nodes[0].visits), double(meet), 0.002 * double(meet));
            EXPECT_GE(n.nodes[0].visits, batch.rays.size() / 2);
            // Random lines are the SAH's own assumption: shares track closely.
            EXPECT_GT(*n.sah_pearson, 0.9);
        }
        // The most important nodes come first.
        const std::vector<size_t> top = top_node_shares(n, 50);
        ASSERT_EQ(top.size(), 50u);
        size_t leaves = 0;
        for (size_t i : top) leaves += n.nodes[i].leaf;
        EXPECT_EQ(leaves, 25u);  // half of each, so a plot shows both
        for (size_t i = 1; i < top.size(); ++i)
            EXPECT_GE(std::max(n.nodes[top[i - 1]].sah, n.nodes[top[i - 1]].measured),
                      std::max(n.nodes[top[i]].sah, n.nodes[top[i]].measured));
    }
}

TEST(CostSweep, ParametersGoToTheKindsThatUseThem) {
    const std::vector<AccelBuildParams> bases = {
        base_of(StructureKind::Bvh), base_of(StructureKind::Kdtree), base_of(StructureKind::Grid)};
    std::vector<std::vector<SweepAxis>> axes;
    // kt: the BVH's and the kd-tree's; lambda: the grid's alone.
    ASSERT_EQ(
        resolve_sweep_kinds(bases, {param("", "kt", 1, 2, 2), param("", "lambda", 1, 4, 3)}, axes),
        "");
    ASSERT_EQ(axes.size(), 3u);
    ASSERT_EQ(axes[0].size(), 1u);
    EXPECT_EQ(axes[0][0].name, "kt");
    ASSERT_EQ(axes[1].size(), 1u);
    EXPECT_EQ(axes[1][0].name, "kt");
    ASSERT_EQ(axes[2].size(), 1u);
    EXPECT_EQ(axes[2][0].values, (std::vector<double>{1, 2.5, 4}));
    // Scoped: the kd-tree's kt only.
    ASSERT_EQ(resolve_sweep_kinds(bases, {param("kdtree", "kt", 1, 2, 2)}, axes), "");
    EXPECT_TRUE(axes[0].empty());
    EXPECT_EQ(axes[1].size(), 1u);
    EXPECT_TRUE(axes[2].empty());
    for (const auto& [p, message] : std::vector<std::pair<SweepParam, std::string>>{
             {param("", "bins", 4, 8, 2), ""},  // the BVH's (placed)
             {param("", "empty-bonus", 0, 2, 2), "outside the valid range"},
             {param("bvh4", "kt", 1, 2, 2), "bvh4 is not a kind of the sweep (bvh, kdtree, grid)"},
             {param("grid", "kt", 1, 2, 2), "--param grid.kt: grid has no such parameter"},
             {param("", "zz", 1, 2, 2), "no kind of the sweep (bvh, kdtree, grid) uses it"}}) {
        SCOPED_TRACE(p.name);
        const std::string err = resolve_sweep_kinds(bases, {p}, axes);
        if (message.empty())
            EXPECT_EQ(err, "");
        else
            EXPECT_NE(err.find(message), std::string::npos) << err;
    }
    // At most two per kind.
    const std::string three = resolve_sweep_kinds(
        {bases[0]},
        {param("", "kt", 1, 2, 2), param("", "ki", 1, 2, 2), param("", "bins", 4, 8, 2)}, axes);
    EXPECT_NE(three.find("two swept parameters already"), std::string::npos) << three;
    // "grid.lambda=1:4:2" parses to a scoped parameter; a name with no kind before its dot stays.
    std::string err;
    EXPECT_EQ(parse_sweep_param("grid.lambda=1:4:2", err)->kind, "grid");
    EXPECT_EQ(parse_sweep_param("grid.lambda=1:4:2", err)->name, "lambda");
    EXPECT_EQ(parse_sweep_param("x.y=1:4:2", err)->name, "x.y");
}

TEST(CostSweep, AcrossKindsTheBestIsTheFastestOfAllAndGpuTimesRankWhenAsked) {
    const Scene s = make_sphere(1500);
    const Accel reference = build_accel(s, base_of(StructureKind::Bvh));
    const RayBatch batch =
        make_ray_batch(s, reference, RayDistribution::Primary, Camera::benchmark(s.bounds), 32, 20);
    std::vector<SweepRequest> parts;
    for (StructureKind k : {StructureKind::Bvh, StructureKind::Grid}) {
        SweepRequest rq;
        rq.scene = &s;
        rq.base = base_of(k);
        rq.traversal = default_traversal(k);
        rq.batch = batch;
        rq.repeat = 1;
        rq.epo = false;
        parts.push_back(rq);
    }
    std::vector<std::vector<SweepAxis>> axes;
    ASSERT_EQ(
        resolve_sweep_kinds({parts[0].base, parts[1].base},
                            {param("", "max-leaf", 1, 8, 3), param("", "lambda", 1, 4, 2)}, axes),
        "");
    parts[0].axes = axes[0];
    parts[1].axes = axes[1];
    // A stand-in GPU clock, deterministic and unlike the CPU's: the more nodes, the faster.
    size_t calls = 0;
    for (SweepRequest& rq : parts) {
        rq.gpu = [&](const Accel& a, const RayBatch& b, double& seconds) {
            ++calls;
            EXPECT_EQ(b.rays.size(), batch.rays.size());
            seconds = 1.0 / double(compute_accel_stats(a, {}).nodes);
            return std::string();
        };
        rq.rank_by = SweepClock::Gpu;
    }
    size_t reported = 0;
    const SweepAcrossResult r =
        run_sweep_across(parts, {}, [&](size_t, int, const SweepSetting&) { ++reported; });
    ASSERT_EQ(r.parts.size(), 2u);
    EXPECT_EQ(r.parts[0].settings.size(), 3u);
    EXPECT_EQ(r.parts[1].settings.size(), 2u);
    EXPECT_EQ(reported, 3u + 2u + 2u);    // the settings and each kind's defaults
    EXPECT_EQ(calls, 3u + 2u + 2u * 2u);  // the defaults are measured twice
    ASSERT_TRUE(r.best);
    std::optional<double> least;
    for (const SweepResult& p : r.parts) {
        EXPECT_EQ(p.ranked_by, SweepClock::Gpu);
        for (const SweepSetting& st : p.settings) {
            ASSERT_TRUE(st.gpu_ns_per_ray());
            least = least ? std::min(*least, *st.gpu_ns_per_ray()) : *st.gpu_ns_per_ray();
        }
    }
    EXPECT_EQ(*r.parts[r.best->first].settings[r.best->second].gpu_ns_per_ray(), *least);
    // Pooled: the correlation of every kind's settings together.
    std::vector<double> sah, ns;
    for (const SweepResult& p : r.parts)
        for (const SweepSetting& st : p.settings)
            sah.push_back(st.sah_cost), ns.push_back(st.measured.ns_per_ray());
    ASSERT_TRUE(r.pooled_cpu.sah.pearson);
    EXPECT_NEAR(*r.pooled_cpu.sah.pearson, *pearson(sah, ns), 1e-12);
    // Without a GPU timer the CPU clock ranks, and no GPU time exists.
    for (SweepRequest& rq : parts) rq.gpu = {};
    const SweepAcrossResult cpu = run_sweep_across(parts);
    for (const SweepResult& p : cpu.parts) {
        EXPECT_EQ(p.ranked_by, SweepClock::Cpu);
        EXPECT_FALSE(p.settings[0].gpu_seconds);
    }
}

TEST(CostSweep, AKindWithoutAxesIsMeasuredOnceWithItsDefaults) {
    const Scene s = make_sphere(800);
    SweepRequest rq;
    rq.scene = &s;
    rq.base = base_of(StructureKind::Kdtree);
    rq.traversal = default_traversal(StructureKind::Kdtree);
    rq.batch = make_ray_batch(s, build_accel(s, rq.base), RayDistribution::Random,
                              Camera::benchmark(s.bounds), 16, 16);
    rq.repeat = 1;
    const SweepResult r = run_sweep(rq);
    ASSERT_EQ(r.settings.size(), 1u);
    EXPECT_TRUE(r.settings[0].values.empty());
    EXPECT_EQ(r.best, 0u);
    EXPECT_EQ(r.settings[0].sah_cost, r.defaults.sah_cost);
}
