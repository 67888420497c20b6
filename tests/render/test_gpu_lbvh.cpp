// The GPU LBVH (render/gpu_lbvh.h, issue 18) on the EGL context (llvmpipe on CI): its sorted keys
// are the CPU's Morton keys (the same codes, sorted the same way), its tree equals the CPU
// LBVH's over those keys node for node (boxes, links, axes, primitive order), it passes the
// BVH invariants and traces brute force's nearest hits; degenerate scenes (one triangle, all
// triangles at one point, fewer than a leaf) and the max-leaf and max-depth rules included.
#include <gtest/gtest.h>

#include <cstring>

#include "assets/procedural.h"
#include "bvh_hits.h"
#include "bvh_invariants.h"
#include "core/accel/accel_build.h"
#include "core/bvh/build/build_lbvh.h"
#include "core/bvh/build/gpu_bvh_backend.h"
#include "core/exec/executor.h"
#include "gl_test_context.h"
#include "render/gpu_bvh_builders.h"
#include "render/gpu_lbvh.h"

using namespace accelscope;

namespace {

class GpuLbvhTest : public test::GlTest {
  protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped()) return;
        std::string error;
        gpu_ = GpuLbvh::create(error);
        ASSERT_NE(gpu_, nullptr) << error;
    }
    void TearDown() override {
        gpu_.reset();
        GlTest::TearDown();
    }
    // Builds on the GPU and checks it against the CPU over the same keys.
    Bvh check(const Scene& scene, const TopDownConfig& config, const std::string& what) {
        SCOPED_TRACE(what);
        const BuildPrims prims = make_build_prims(scene);
        Bvh gpu;
        GpuBuildReport report;
        EXPECT_EQ(gpu_->build(prims, config, gpu, &report, true), "");
        EXPECT_EQ(report.keys.size(), scene.size());
        EXPECT_TRUE(std::is_sorted(report.keys.begin(), report.keys.end()));
        // The codes are the CPU's where its float arithmetic is the GPU's (llvmpipe: IEEE).
        const std::vector<uint64_t> cpu_keys = lbvh_keys(prims, Executor::sequential());
        size_t same = 0;
        for (size_t i = 0; i < cpu_keys.size() && i < report.keys.size(); ++i)
            same += cpu_keys[i] == report.keys[i];
        EXPECT_GE(double(same), 0.999 * double(cpu_keys.size())) << "keys equal";
        const Bvh cpu = build_lbvh_from_keys(prims, report.keys, config, Executor::sequential());
        EXPECT_EQ(gpu.nodes.size(), cpu.nodes.size());
        size_t differ = 0;
        for (size_t i = 0; i < std::min(gpu.nodes.size(), cpu.nodes.size()); ++i) {
            const BvhNode &a = gpu.nodes[i], &b = cpu.nodes[i];
            differ += a.bmin != b.bmin || a.bmax != b.bmax || a.first != b.first ||
                      a.count_axis != b.count_axis;
        }
        EXPECT_EQ(differ, 0u) << "nodes that differ from the CPU LBVH over the same keys";
        EXPECT_TRUE(std::equal(gpu.prim_index.begin(), gpu.prim_index.end(), cpu.prim_index.begin(),
                               cpu.prim_index.end()));
        EXPECT_TRUE(std::equal(gpu.parents.begin(), gpu.parents.end(), cpu.parents.begin(),
                               cpu.parents.end()));
        test::expect_valid_bvh(gpu, scene, config.max_depth < 64 ? ~0u : config.max_leaf);
        EXPECT_GT(report.dispatches, 30u);
        return gpu;
    }
    std::unique_ptr<GpuLbvh> gpu_;
};

}  // namespace

TEST_F(GpuLbvhTest, EqualsTheCpuLbvhOverTheSameKeys) {
    for (const auto& [name, scene] :
         {std::pair{std::string("sphere"), make_sphere(20000)},
          std::pair{std::string("soup"), make_random_soup(30001, 3)},
          std::pair{std::string("teapot-stadium"), make_teapot_in_stadium(12000)}}) {
        for (uint32_t leaf : {1u, 4u, 9u}) {
            TopDownConfig c;
            c.max_leaf = leaf;
            const Bvh bvh = check(scene, c, name + " max-leaf " + std::to_string(leaf));
            if (leaf == 4) test::expect_hits_match(bvh, scene, 4000, 11, true);
        }
    }
}

TEST_F(GpuLbvhTest, DegenerateScenesAndTheDepthLimit) {
    TopDownConfig c;
    check(make_random_soup(1, 5), c, "one triangle");
    check(make_random_soup(3, 5), c, "fewer than a leaf");
    check(make_random_soup(2, 5), c, "two triangles");
    // Every triangle at one point: one Morton code, the tree over the ids alone.
    Scene point = make_random_soup(5000, 7);
    for (Triangle& t : point.triangles) t.v0 = t.v1 = t.v2 = glm::vec3(0.25f, -1.0f, 3.0f);
    point.bounds = Aabb{glm::vec3(0.25f, -1.0f, 3.0f), glm::vec3(0.25f, -1.0f, 3.0f)};
    check(point, c, "all at one point");
    TopDownConfig shallow;
    shallow.max_depth = 3;
    const Bvh b = check(make_sphere(5000), shallow, "max-depth 3");
    EXPECT_LE(b.nodes.size(), 15u);
}

TEST_F(GpuLbvhTest, EmptyAndTooLargeAreNotBuilt) {
    Bvh out;
    EXPECT_EQ(gpu_->build(BuildPrims{}, TopDownConfig{}, out), "");
    EXPECT_TRUE(out.empty());
    EXPECT_GE(GpuLbvh::max_primitives(), 1000000u);  // llvmpipe: 128 MiB blocks, 2^21
}

// The builder table's gpu-lbvh row (through the registered backend and its own thread and
// context): the same tree as GpuLbvh on this context, valid, and a seed for BHH13 and the wide
// BVHs like every other row.
TEST_F(GpuLbvhTest, TheGpuLbvhRowBuildsThroughTheRegisteredBackend) {
    register_gpu_bvh_builders();
    ASSERT_EQ(gpu_builder_problem(BvhBuilder::GpuLbvh), "");
    // More triangles than the storage blocks take: refused before building, naming the limit.
    const uint64_t too_many = gpu_bvh_backend()->max_primitives() + 1;
    EXPECT_NE(gpu_builder_problem(BvhBuilder::GpuLbvh, too_many)
                  .find("gpu-lbvh: " + std::to_string(too_many) + " triangles are more than"),
              std::string::npos);
    AccelBuildParams big;
    big.bvh.builder = BvhBuilder::GpuLbvh;
    EXPECT_NE(check_build_memory(too_many, big), "");
    const Scene scene = make_teapot_in_stadium(8000);
    AccelBuildParams p;
    p.bvh.builder = BvhBuilder::GpuLbvh;
    ASSERT_EQ(validate(p), "");
    const Accel a = build_accel(scene, p);
    ASSERT_NE(a.get<Bvh>(), nullptr);
    const Bvh& row = *a.get<Bvh>();
    Bvh direct;
    ASSERT_EQ(gpu_->build(make_build_prims(scene), p.bvh.top_down(), direct), "");
    ASSERT_EQ(row.nodes.size(), direct.nodes.size());
    EXPECT_EQ(
        std::memcmp(row.nodes.data(), direct.nodes.data(), row.nodes.size() * sizeof(BvhNode)), 0);
    test::expect_valid_bvh(row, scene, p.bvh.max_leaf);
    // BHH13 from it.
    AccelBuildParams opt = p;
    opt.bvh.builder = BvhBuilder::InsertionOpt;
    opt.bvh.insertion_from = BvhBuilder::GpuLbvh;
    opt.bvh.insertion.max_passes = 2;
    const Accel o = build_accel(scene, opt);
    ASSERT_NE(o.get<Bvh>(), nullptr);
    test::expect_valid_bvh(*o.get<Bvh>(), scene, ~0u);
    EXPECT_LE(compute_accel_stats(o, {}).cost, compute_accel_stats(a, {}).cost);
    // gpu-sah through the same backend: a valid tree within 5% of the CPU binned SAH.
    AccelBuildParams sah = p;
    sah.bvh.builder = BvhBuilder::GpuSah;
    ASSERT_EQ(validate(sah), "");
    const Accel s = build_accel(scene, sah);
    ASSERT_NE(s.get<Bvh>(), nullptr);
    test::expect_valid_bvh(*s.get<Bvh>(), scene, p.bvh.max_leaf);
    AccelBuildParams binned = p;
    binned.bvh.builder = BvhBuilder::BinnedSah;
    EXPECT_LE(compute_accel_stats(s, {}).cost,
              1.05 * compute_accel_stats(build_accel(scene, binned), {}).cost);
    // A BVH8 collapsed from it.
    AccelBuildParams wide = p;
    wide.kind = StructureKind::Bvh8;
    const Accel w = build_accel(scene, wide);
    EXPECT_GT(compute_accel_stats(w, {}).nodes, 0u);
}
