// VBHH13's task-pool binned-SAH build (render/gpu_sah.h, issue 18) on the EGL context (llvmpipe
// on CI): valid trees (every primitive once, tight boxes, children inside parents, parent links,
// leaves within max-leaf), brute force's nearest hits, SAH within 5% of the CPU's binned SAH;
// the pool terminates on one triangle, all triangles at one point and a task buffer too small
// (it grows and redoes the build), and its records tell which phase built each node.
#include <gtest/gtest.h>

#include "assets/procedural.h"
#include "bvh_hits.h"
#include "bvh_invariants.h"
#include "core/bvh/build/build_binned_sah.h"
#include "core/bvh/stats/bvh_stats.h"
#include "gl_test_context.h"
#include "render/gpu_sah.h"

using namespace accelscope;

namespace {

class GpuSahTest : public test::GlTest {
  protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped()) return;
        std::string error;
        gpu_ = GpuSah::create(error);
        ASSERT_NE(gpu_, nullptr) << error;
    }
    void TearDown() override {
        gpu_.reset();
        GlTest::TearDown();
    }
    Bvh build(const Scene& scene, const BinnedSahConfig& c, GpuPoolReport* pool = nullptr,
              uint32_t capacity = 0) {
        Bvh out;
        EXPECT_EQ(gpu_->build(make_build_prims(scene), c, out, nullptr, pool, capacity), "");
        return out;
    }
    std::unique_ptr<GpuSah> gpu_;
};

}  // namespace

TEST_F(GpuSahTest, ValidTreesWithinFivePercentOfTheCpuBinnedSah) {
    for (const auto& [name, scene] :
         {std::pair{std::string("sphere"), make_sphere(6000)},
          std::pair{std::string("soup"), make_random_soup(5000, 3)},
          std::pair{std::string("teapot-stadium"), make_teapot_in_stadium(4000)}}) {
        SCOPED_TRACE(name);
        BinnedSahConfig c;
        GpuPoolReport pool;
        const Bvh gpu = build(scene, c, &pool);
        test::expect_valid_bvh(gpu, scene, c.max_leaf);
        test::expect_hits_match(gpu, scene, 3000, 5, true);
        const Bvh cpu = build_binned_sah(make_build_prims(scene), c, Executor::sequential());
        const double g = compute_stats(gpu, c.cost).sah_cost,
                     s = compute_stats(cpu, c.cost).sah_cost;
        EXPECT_LE(g, 1.05 * s) << "gpu " << g << ", cpu " << s;
        EXPECT_GT(pool.rounds, 0u);
        EXPECT_EQ(pool.grows, 0u);
        ASSERT_EQ(pool.node_phase.size(), gpu.nodes.size());
        EXPECT_EQ(pool.sequence.size(), pool.tasks);
        EXPECT_EQ(pool.phase.size(), pool.tasks);
        EXPECT_GE(pool.tasks, gpu.nodes.size());  // a task per node, two for a large one
        EXPECT_EQ(pool_timeline(pool, 10).clock.size(), 10u);
        size_t large = 0;
        for (uint8_t p : pool.node_phase) large += p == 1;
        EXPECT_GT(large, 0u) << "the top nodes are split by many workgroups together";
    }
}

TEST_F(GpuSahTest, DegenerateScenesAndASmallTaskBuffer) {
    BinnedSahConfig c;
    test::expect_valid_bvh(build(make_random_soup(1, 5), c), make_random_soup(1, 5), 1);
    Scene point = make_random_soup(1500, 7);
    for (Triangle& t : point.triangles) t.v0 = t.v1 = t.v2 = glm::vec3(0.25f, -1.0f, 3.0f);
    point.bounds = Aabb{glm::vec3(0.25f, -1.0f, 3.0f), glm::vec3(0.25f, -1.0f, 3.0f)};
    test::expect_valid_bvh(build(point, c), point, c.max_leaf);
    const Scene s = make_sphere(3000);
    GpuPoolReport pool;
    const Bvh grown = build(s, c, &pool, 1000);
    EXPECT_GT(pool.grows, 0u);
    test::expect_valid_bvh(grown, s, c.max_leaf);
    Bvh out;
    EXPECT_EQ(gpu_->build(BuildPrims{}, c, out), "");
    EXPECT_TRUE(out.empty());
    c.bins = 64;
    EXPECT_NE(gpu_->build(make_build_prims(s), c, out).find("outside the GPU build's range"),
              std::string::npos);
}
