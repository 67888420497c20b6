// The GPU tracer's compute kernels (render/gpu_tracer.h) on EGL surfaceless (llvmpipe here, skipped
// where EGL is unavailable), against the CPU traversals on the same rays:
//  - BVH stack and stackless, BVH4 and BVH8 (the wide reference order), grid DDA, closest and
//    any hit:
//    every ray's nearest primitive is the CPU's, t the
//    CPU's within a relative 1e-6 (bit for bit where the GPU divides in IEEE, as llvmpipe does),
//    and the per-ray box and primitive test counts are CountingObserver's for that traversal;
//  - random rays, camera rays, diffuse bounces, rays with zero direction components and rays aimed
//    at vertices and edges, on the default scene and on a scan from ../shared when it is there;
//  - a broken kernel source is reported with its file and line; a kind without a kernel, and
//    tracing before an upload, are refused with a message; an empty scene gives misses.
#include <cmath>
#include <random>

#include "assets/load_scene.h"
#include "assets/procedural.h"
#include "core/accel/accel_build.h"
#include "core/accel/structure_kinds.h"
#include "core/bvh/build/build.h"
#include "core/render/ray_gen.h"
#include "gl_test_context.h"
#include "ray_sampling.h"
#include "render/gl.h"
#include "render/gpu_tracer.h"
#include "shared_scenes.h"

using namespace accelscope;

namespace {

class GpuTracerTest : public test::GlTest {
  protected:
    // Traces `rays` on the GPU and the CPU with every GPU kernel, closest and any hit.
    void check(const Scene& scene, const std::vector<Ray>& rays, const std::string& what) {
        for (StructureKind kind : structure_kinds()) check(scene, rays, what, kind);
    }
    void check(const Scene& scene, const std::vector<Ray>& rays, const std::string& what,
               StructureKind kind) {
        AccelBuildParams params;
        params.kind = kind;
        const Accel accel = build_accel(scene, params);
        std::string error;
        const auto gpu = GpuTracer::create(error);
        ASSERT_NE(gpu, nullptr) << error;
        ASSERT_EQ(gpu->upload(scene, accel), "");
        const Triangle* tris = scene.triangles.data();
        for (Traversal t : GpuTracer::traversals()) {
            if (structure_of(t) != kind) continue;
            for (bool any : {false, true}) {
                SCOPED_TRACE(what + ", " + structure_name(kind) + " " + traversal_name(t) +
                             (any ? ", any hit" : ", closest"));
                GpuTraceResult out;
                ASSERT_EQ(gpu->trace(rays, {t, any}, out), "");
                ASSERT_EQ(out.hits.size(), rays.size());
                size_t wrong_prim = 0, wrong_t = 0, exact_t = 0, wrong_counts = 0, hits = 0;
                for (size_t i = 0; i < rays.size(); ++i) {
                    CountingObserver c;
                    Hit ref;
                    bool ref_hit;
                    if (any) {
                        ref_hit = intersect_any(accel, t, tris, rays[i], c);
                    } else {
                        ref_hit = intersect_closest(accel, t, tris, rays[i], ref, c);
                    }
                    const Hit& g = out.hits[i];
                    hits += ref_hit;
                    if (any) {
                        wrong_prim += g.valid() != ref_hit;
                    } else {
                        wrong_prim += g.prim != ref.prim;
                        if (ref.valid() && g.prim == ref.prim) {
                            exact_t += g.t == ref.t;
                            wrong_t += std::abs(g.t - ref.t) > 1e-6f * std::abs(ref.t);
                        }
                    }
                    // The grid kernel's mailbox is a ring of 8 (trace_grid.glsl): a
                    // triangle met again beyond it is tested again, never skipped.
                    wrong_counts +=
                        out.box_tests[i] != c.box_tests ||
                        (kind == StructureKind::Grid ? out.prim_tests[i] < c.prim_tests
                                                     : out.prim_tests[i] != c.prim_tests);
                }
                EXPECT_EQ(wrong_prim, 0u);
                EXPECT_EQ(wrong_t, 0u);
                EXPECT_EQ(wrong_counts, 0u);
                EXPECT_GT(hits, rays.size() / 20);
                if (!any) {
                    EXPECT_EQ(exact_t, hits) << "llvmpipe divides in IEEE: t bit for bit";
                }
            }
        }
    }
};

}  // namespace

TEST_F(GpuTracerTest, KernelsGiveTheCpuHitsAndCountsOnTheDefaultScene) {
    const Scene scene = make_default_scene();
    std::vector<Ray> rays = test::random_rays(scene.bounds, 3000, 5);
    const std::vector<Ray> cam = test::camera_rays(scene.bounds, 64, 40);
    rays.insert(rays.end(), cam.begin(), cam.end());
    check(scene, rays, "random and camera rays");
    check(scene, test::edge_rays(scene, 1500, 3), "edge rays");
    // Diffuse bounces from the camera rays' hits.
    const Bvh bvh = build_bvh(scene, BvhBuildParams{});
    std::vector<Ray> diffuse;
    for (size_t i = 0; i < cam.size(); ++i) {
        Hit h;
        if (intersect_closest(Accel::borrow(bvh), Traversal::Stack, scene.triangles.data(), cam[i],
                              h))
            diffuse.push_back(bounce_ray(scene, cam[i], h, Bounce::Diffuse, 1, uint32_t(i)));
    }
    check(scene, diffuse, "diffuse rays");
}

// Tiles and persistent threads hand the rays out differently; every ray's result is the same.
TEST_F(GpuTracerTest, SchedulesGiveTheSameResultsAsRows) {
    const Scene scene = make_default_scene();
    constexpr uint32_t kW = 72, kH = 45;  // not a multiple of the 8 x 8 tiles
    const std::vector<Ray> rays = test::camera_rays(scene.bounds, kW, kH);
    std::string error;
    const auto gpu = GpuTracer::create(error);
    ASSERT_NE(gpu, nullptr) << error;
    uint32_t max_rounds = 0;
    for (StructureKind kind : structure_kinds()) {
        AccelBuildParams params;
        params.kind = kind;
        const Accel accel = build_accel(scene, params);
        ASSERT_EQ(gpu->upload(scene, accel), "");
        for (Traversal t : GpuTracer::traversals()) {
            if (structure_of(t) != kind) continue;
            GpuTraceResult rows;
            ASSERT_EQ(gpu->trace(rays, {t, false}, rows), "");
            // Persistent with one workgroup: each invocation traces ~50 rays, beyond llvmpipe's
            // loop budget, so the rounds of the pool are exercised.
            for (uint32_t groups : {0u, 1u, 2048u}) {
                const GpuSchedule sch = groups ? GpuSchedule::Persistent : GpuSchedule::Tiles;
                SCOPED_TRACE(std::string(traversal_name(t)) + " " + gpu_schedule_name(sch) + " " +
                             std::to_string(groups));
                GpuTraceResult other;
                ASSERT_EQ(gpu->trace(rays, {t, false, sch, kW, groups}, other), "");
                if (groups == 1) max_rounds = std::max(max_rounds, other.persistent_rounds);
                // One ray or none per invocation: one round, every ray fetched exactly once.
                if (groups == 2048) {
                    EXPECT_EQ(other.persistent_rounds, 1u);
                }
                size_t differ = 0;
                for (size_t i = 0; i < rays.size(); ++i)
                    differ += other.hits[i].prim != rows.hits[i].prim ||
                              other.hits[i].t != rows.hits[i].t ||
                              other.box_tests[i] != rows.box_tests[i] ||
                              other.prim_tests[i] != rows.prim_tests[i];
                EXPECT_EQ(differ, 0u);
            }
        }
    }
    GpuTraceResult out;
    EXPECT_NE(gpu->trace(rays, {Traversal::GridDda, false, GpuSchedule::Tiles, 7}, out), "");
    EXPECT_EQ(parse_gpu_schedule("tiles"), GpuSchedule::Tiles);
    EXPECT_EQ(parse_gpu_schedule("persistent"), GpuSchedule::Persistent);
    EXPECT_FALSE(parse_gpu_schedule("warp"));
    EXPECT_GE(max_rounds, 1u);
}

// Persistent threads over many rays per invocation: on llvmpipe each invocation runs out of its
// loop budget (65,535 iterations over all its loops) long before the pool is empty, the rays it
// was tracing are cut and the rest never fetched; the next rounds trace them, and every ray's
// result is the one-ray-per-invocation kernel's.
TEST_F(GpuTracerTest, PersistentRoundsFinishWhatTheLoopBudgetCut) {
    const Scene scene = make_default_scene();
    constexpr uint32_t kW = 256, kH = 256;
    const std::vector<Ray> rays = test::camera_rays(scene.bounds, kW, kH);
    std::string error;
    const auto gpu = GpuTracer::create(error);
    ASSERT_NE(gpu, nullptr) << error;
    for (StructureKind kind : {StructureKind::Bvh, StructureKind::Kdtree}) {
        AccelBuildParams params;
        params.kind = kind;
        const Accel accel = build_accel(scene, params);
        ASSERT_EQ(gpu->upload(scene, accel), "");
        const Traversal t = default_traversal(kind);
        GpuTraceResult rows, pool;
        ASSERT_EQ(gpu->trace(rays, {t, false}, rows), "");
        ASSERT_EQ(gpu->trace(rays, {t, false, GpuSchedule::Persistent, 0, 1}, pool), "");
        size_t differ = 0;
        for (size_t i = 0; i < rays.size(); ++i)
            differ += pool.hits[i].prim != rows.hits[i].prim || pool.hits[i].t != rows.hits[i].t ||
                      pool.box_tests[i] != rows.box_tests[i] ||
                      pool.prim_tests[i] != rows.prim_tests[i];
        EXPECT_EQ(differ, 0u) << traversal_name(t);
        const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        if (renderer.find("llvmpipe") != std::string::npos) {
            EXPECT_GT(pool.persistent_rounds, 1u) << "1024 rays per invocation within the budget";
            std::printf("%s: %u rounds\n", traversal_name(t), pool.persistent_rounds);
        }
    }
}

// llvmpipe ends shader loops silently after 65,535 iterations: a kernel whose loop ends before
// its condition says so is reported, not returned as a finished ray (elsewhere it just runs).
TEST_F(GpuTracerTest, ACutLoopIsReportedNotReturnedAsAHit) {
    std::string error;
    const auto gpu = GpuTracer::create_from(
        GpuTracer::common_source(),
        "bool traverse() {\n  uint k = 0u;\n  for (; k < 70000u + u_count; ++k) g_box_tests += 1u;"
        "\n  if (k < 70000u + u_count) g_cut = true;\n  return true;\n}\n",
        error);
    ASSERT_NE(gpu, nullptr) << error;
    const Scene scene = make_default_scene();
    const Bvh bvh = build_bvh(scene, BvhBuildParams{});
    ASSERT_EQ(gpu->upload(scene, Accel::borrow(bvh)), "");
    const std::vector<Ray> rays = test::camera_rays(scene.bounds, 8, 8);
    GpuTraceResult out;
    const std::string err = gpu->trace(rays, {Traversal::Stack, false}, out);
    const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer.find("llvmpipe") != std::string::npos) {
        EXPECT_NE(err.find("a shader loop was cut"), std::string::npos) << err;
    } else {
        EXPECT_EQ(err, "");
        EXPECT_EQ(out.box_tests[0], 70064u);
    }
}

TEST_F(GpuTracerTest, KernelsGiveTheCpuHitsOnAScan) {
    const auto path = test::shared_scene("scanned/stanford-bunny.obj");
    ACCELSCOPE_REQUIRE_SHARED_SCENE(path);
    const LoadResult r = load_scene(path.string());
    ASSERT_TRUE(r) << r.error;
    check(*r.scene, test::random_rays(r.scene->bounds, 2000, 9), "bunny random rays");
}

TEST_F(GpuTracerTest, ErrorsAreMessagesNotCrashes) {
    std::string error;
    // A kernel with an undeclared name on its line 3.
    const auto broken = GpuTracer::create_from("void helper() {}\n",
                                               "void main() {\n  int x = 1;\n  y = x;\n}\n", error);
    EXPECT_EQ(broken, nullptr);
    EXPECT_NE(error.find("render/shaders/trace_bvh.glsl:3"), std::string::npos) << error;
    EXPECT_NE(error.find("compile error"), std::string::npos) << error;
    debug().reset();  // the driver reports the failed compile through KHR_debug too

    const auto gpu = GpuTracer::create(error);
    ASSERT_NE(gpu, nullptr) << error;
    GpuTraceResult out;
    const std::vector<Ray> rays(4, Ray{});
    EXPECT_EQ(gpu->trace(rays, {}, out), "nothing uploaded to the GPU tracer");
    const Scene scene = make_default_scene();
    const Bvh bvh = build_bvh(scene, BvhBuildParams{});
    ASSERT_EQ(gpu->upload(scene, Accel::borrow(bvh)), "");
    EXPECT_NE(gpu->trace(rays, {Traversal::StackAxis, false}, out).find("has no GPU kernel"),
              std::string::npos);
    // An empty scene: every ray misses, nothing dispatched.
    const Scene empty;
    const Bvh none = build_bvh(empty, BvhBuildParams{});
    ASSERT_EQ(gpu->upload(empty, Accel::borrow(none)), "");
    ASSERT_EQ(gpu->trace(rays, {}, out), "");
    for (const Hit& h : out.hits) EXPECT_FALSE(h.valid());
    EXPECT_EQ(debug().errors(), 0u);
}
