// The ray-traced view: the background job's image is core render()'s image for the same camera
// and mode, a newer request replaces a running one, and the texture drawn over the viewport reads
// back pixel for pixel as that image.
#include <memory>

#include "assets/procedural.h"
#include "core/bvh/build/build.h"
#include "core/render/orbit_camera.h"
#include "core/render/raytrace_job.h"
#include "core/render/renderer.h"
#include "gl_test_context.h"
#include "render/image_quad.h"
#include "render/readback.h"

using namespace accelscope;

namespace {

constexpr uint32_t kW = 240, kH = 150;

struct Fixture {
    Scene scene = make_sphere(2000);
    std::shared_ptr<const Bvh> bvh =
        std::make_shared<const Bvh>(build_bvh(scene, BvhBuildParams{}));
    RenderSettings settings(RenderMode mode) const {
        RenderSettings s;
        s.mode = mode;
        s.width = kW;
        s.height = kH;
        OrbitCamera cam;
        cam.reset(scene.bounds);
        cam.orbit(40.0f, 15.0f);  // not just the benchmark camera
        s.camera = cam.camera();
        return s;
    }
};

TEST(RaytraceJob, ImageEqualsCoreRenderInEveryMode) {
    const Fixture f;
    RaytraceJob job;
    for (RenderMode mode : render_modes()) {
        const RenderSettings s = f.settings(mode);
        EXPECT_TRUE(job.request(f.scene, f.bvh, s));
        EXPECT_FALSE(job.request(f.scene, f.bvh, s)) << "the same request does not restart";
        job.wait();
        const std::optional<RaytracePass> got = job.take();
        ASSERT_TRUE(got) << render_mode_name(mode);
        EXPECT_TRUE(got->final()) << "after wait() the newest pass is the full image";
        EXPECT_FALSE(job.take()) << "a result is handed out once";
        const RenderResult expected = render(f.scene, *f.bvh, s);
        EXPECT_EQ(got->result.image.pixels, expected.image.pixels) << render_mode_name(mode);
    }
}

TEST(RaytraceJob, NewerRequestReplacesTheRunningOne) {
    const Fixture f;
    RaytraceJob job;
    RenderSettings a = f.settings(RenderMode::Shaded), b = f.settings(RenderMode::BoxTests);
    a.width = b.width = 640;
    a.height = b.height = 400;
    job.request(f.scene, f.bvh, a);
    job.request(f.scene, f.bvh, b);  // stops a first
    job.wait();
    const std::optional<RaytracePass> got = job.take();
    ASSERT_TRUE(got);
    EXPECT_EQ(got->result.image.pixels, render(f.scene, *f.bvh, b).image.pixels);
    EXPECT_FALSE(job.running());
}

TEST(RaytraceJob, ProgressivePassesGrowToTheFullImage) {
    const Fixture f;
    RaytraceJob job;
    std::vector<RaytracePass> passes;  // appended on the worker thread, read after wait()
    job.set_pass_callback([&](const RaytracePass& p) { passes.push_back(p); });
    const RenderSettings s = f.settings(RenderMode::Shaded);
    job.request(f.scene, f.bvh, s);
    job.wait();
    ASSERT_EQ(passes.size(), 3u);
    EXPECT_EQ(job.passes_done(), 3u);
    for (size_t i = 0; i < passes.size(); ++i) {
        const uint32_t scale = RaytraceJob::kPassScales[i];
        EXPECT_EQ(passes[i].scale, scale);
        RenderSettings small = s;
        small.width = kW / scale;
        small.height = kH / scale;
        ASSERT_EQ(passes[i].result.image.width, small.width);
        ASSERT_EQ(passes[i].result.image.height, small.height);
        // Each pass is core render() of the same camera at that size.
        EXPECT_EQ(passes[i].result.image.pixels, render(f.scene, *f.bvh, small).image.pixels)
            << "pass " << i;
    }
    EXPECT_TRUE(passes.back().final());
    // Not progressive: the full image only.
    passes.clear();
    job.set_progressive(false);
    job.request(f.scene, f.bvh, f.settings(RenderMode::Depth));
    job.wait();
    ASSERT_EQ(passes.size(), 1u);
    EXPECT_TRUE(passes[0].final());
}

class ImageQuadTest : public test::GlTest {};

TEST_F(ImageQuadTest, DrawnImageReadsBackUnchanged) {
    auto target = make_target(kW, kH);
    const Fixture f;
    const RenderResult r = render(f.scene, *f.bvh, f.settings(RenderMode::BoxTests));
    ImageQuad quad;
    ASSERT_EQ(quad.init(), "");
    quad.upload(r.image);
    quad.draw(kW, kH);
    const Image back = read_framebuffer(kW, kH);
    EXPECT_EQ(back.pixels, r.image.pixels);
    EXPECT_EQ(debug().errors(), 0u);
}

}  // namespace
