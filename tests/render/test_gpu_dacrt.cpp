// Divide-and-conquer ray tracing through VBHH13's task pool (render/gpu_dacrt.h, issue 18) on the
// EGL context (llvmpipe on CI), against brute force on the same rays: every ray's nearest
// primitive, t bit for bit (llvmpipe divides in IEEE), random, camera, diffuse and edge rays on
// the default scene and on a scan from ../shared when it is there; each ray's counted tests sum
// to the run's totals (which vary a little between runs: cells run at once, and how many rays a
// cell keeps depends on the hits found before it). The pool terminates on an empty scene, one
// triangle, all triangles at one point, rays in many small batches and a record buffer far too
// small (it grows and redoes).
#include <gtest/gtest.h>

#include "assets/load_scene.h"
#include "assets/procedural.h"
#include "core/brute_force_batch.h"
#include "core/bvh/build/build.h"
#include "core/render/ray_gen.h"
#include "gl_test_context.h"
#include "ray_sampling.h"
#include "render/gpu_tracer.h"
#include "shared_scenes.h"

using namespace accelscope;

namespace {

class GpuDacrtTest : public test::GlTest {
  protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped()) return;
        std::string error;
        gpu_ = GpuTracer::create(error);
        ASSERT_NE(gpu_, nullptr) << error;
    }
    void TearDown() override {
        gpu_.reset();
        GlTest::TearDown();
    }
    // DACRT's hits of `rays` against brute force's; returns the run.
    GpuTraceResult check(const Scene& scene, const std::vector<Ray>& rays,
                         GpuTraceRequest req = {}) {
        req.method = GpuMethod::Dacrt;
        EXPECT_EQ(gpu_->upload_scene(scene), "");
        GpuTraceResult out;
        EXPECT_EQ(gpu_->trace(rays, req, out), "");
        if (out.hits.size() != rays.size()) {
            ADD_FAILURE() << "no hits";
            return out;
        }
        std::vector<Hit> ref;
        brute_force_closest_batch(scene, rays, ref);
        size_t wrong_prim = 0, wrong_t = 0;
        uint64_t box = 0, prim = 0;
        for (size_t i = 0; i < rays.size(); ++i) {
            wrong_prim += out.hits[i].prim != ref[i].prim;
            wrong_t += ref[i].valid() && out.hits[i].prim == ref[i].prim &&
                       (out.hits[i].t != ref[i].t || out.hits[i].u != ref[i].u ||
                        out.hits[i].v != ref[i].v);
            box += out.box_tests[i];
            prim += out.prim_tests[i];
        }
        EXPECT_EQ(wrong_prim, 0u);
        EXPECT_EQ(wrong_t, 0u) << "llvmpipe divides in IEEE: t, u and v bit for bit";
        if (req.dacrt_counts) {
            EXPECT_EQ(box, out.dacrt.box_tests);
            EXPECT_EQ(prim, out.dacrt.prim_tests);
        } else {
            EXPECT_EQ(box + prim, 0u);
        }
        return out;
    }
    std::unique_ptr<GpuTracer> gpu_;
};

}  // namespace

TEST_F(GpuDacrtTest, EqualsBruteForceOnTheDefaultScene) {
    const Scene scene = make_default_scene();
    std::vector<Ray> rays = test::random_rays(scene.bounds, 3000, 5);
    const std::vector<Ray> cam = test::camera_rays(scene.bounds, 96, 64);
    rays.insert(rays.end(), cam.begin(), cam.end());
    const std::vector<Ray> edge = test::edge_rays(scene, 1500, 3);
    rays.insert(rays.end(), edge.begin(), edge.end());
    const Bvh bvh = build_bvh(scene, BvhBuildParams{});
    for (size_t i = 0; i < cam.size(); ++i) {
        Hit h;
        if (intersect_closest(Accel::borrow(bvh), Traversal::Stack, scene.triangles.data(), cam[i],
                              h))
            rays.push_back(bounce_ray(scene, cam[i], h, Bounce::Diffuse, 1, uint32_t(i)));
    }
    const GpuTraceResult out = check(scene, rays);
    size_t hits = 0;
    for (const Hit& h : out.hits) hits += h.valid();
    EXPECT_GT(hits, rays.size() / 4);
    const GpuDacrtReport& r = out.dacrt;
    EXPECT_EQ(r.batches, 1u);
    EXPECT_GT(r.tasks, 100u) << "cells split and traced by the pool";
    EXPECT_GT(r.rounds, 0u);
    EXPECT_EQ(r.pool.sequence.size(), r.tasks);
    // Fewer triangle tests than brute force's rays x triangles by far.
    EXPECT_LT(double(r.prim_tests), 0.05 * double(rays.size()) * double(scene.size()));
    // Without per-ray counts: the same hits, only the totals.
    GpuTraceRequest quiet;
    quiet.dacrt_counts = false;
    const GpuTraceResult q = check(scene, rays, quiet);
    // Cells are traced at once, so how many lose rays to hits found first varies a little.
    EXPECT_NEAR(double(q.dacrt.prim_tests), double(r.prim_tests), 0.2 * double(r.prim_tests));
}

TEST_F(GpuDacrtTest, EqualsBruteForceOnAScan) {
    const auto path = test::shared_scene("scanned/stanford-bunny.obj");
    ACCELSCOPE_REQUIRE_SHARED_SCENE(path);
    const LoadResult r = load_scene(path.string());
    ASSERT_TRUE(r) << r.error;
    const Scene* scene = &*r.scene;
    std::vector<Ray> rays = test::camera_rays(scene->bounds, 128, 96);
    const std::vector<Ray> random = test::random_rays(scene->bounds, 4000, 9);
    rays.insert(rays.end(), random.begin(), random.end());
    check(*scene, rays);
}

TEST_F(GpuDacrtTest, DegenerateScenesSmallBatchesAndTooFewRecords) {
    const Scene empty;
    const std::vector<Ray> some = test::random_rays(Aabb{glm::vec3(-1), glm::vec3(1)}, 500, 2);
    const GpuTraceResult none = check(empty, some);
    for (const Hit& h : none.hits) EXPECT_FALSE(h.valid());
    const Scene one = make_random_soup(1, 5);
    check(one, test::random_rays(one.bounds, 2000, 4));
    // All triangles at one point: no split separates them; rays aimed at the point.
    Scene point = make_random_soup(1500, 7);
    const glm::vec3 p(0.25f, -1.0f, 3.0f);
    for (Triangle& t : point.triangles) {
        t.v0 = p;
        t.v1 = p + glm::vec3(1e-3f, 0.0f, 0.0f);
        t.v2 = p + glm::vec3(0.0f, 1e-3f, 0.0f);
    }
    point.recompute_bounds();
    std::vector<Ray> at_point = test::random_rays(point.bounds, 1000, 8);
    for (size_t i = 0; i < 300; ++i) {
        Ray r;
        r.origin = p + glm::vec3(0.3f * float(i % 7) - 1.0f, 0.2f * float(i % 5) - 0.5f, 2.0f);
        r.dir = p + glm::vec3(3e-4f, 3e-4f, 0.0f) - r.origin;
        at_point.push_back(r);
    }
    const GpuTraceResult pt = check(point, at_point);
    size_t hits = 0;
    for (const Hit& h : pt.hits) hits += h.valid();
    EXPECT_GE(hits, 300u);
    // Many batches of 256 rays, and 4 task records to start with: grown and redone.
    const Scene s = make_default_scene();
    GpuTraceRequest small;
    small.dacrt_batch = 256;
    small.dacrt_records = 4;
    const GpuTraceResult b = check(s, test::camera_rays(s.bounds, 64, 40), small);
    EXPECT_EQ(b.dacrt.batches, 10u);
    EXPECT_GT(b.dacrt.grows, 0u);
}

TEST_F(GpuDacrtTest, NeedsTheScene) {
    GpuTraceResult out;
    GpuTraceRequest req;
    req.method = GpuMethod::Dacrt;
    EXPECT_NE(gpu_->trace(test::random_rays(Aabb{glm::vec3(-1), glm::vec3(1)}, 10, 1), req, out),
              "");
}
