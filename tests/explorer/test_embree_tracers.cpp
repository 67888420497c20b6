// The View panel's Embree tracers (app/explorer/embree_tracers.h): in a build with Embree, the
// ray-traced view traced by rtcIntersect1 / rtcIntersect8 shows the triangles our BVH8 kernels
// show, pixel for pixel but for a few ties on shared edges; the names offered follow the build
// and the CPU, and an unknown or unavailable name is refused with the reason.
#include <gtest/gtest.h>

#include "app/explorer/embree_tracers.h"
#include "assets/procedural.h"
#include "core/accel/accel_build.h"
#include "core/render/renderer.h"

using namespace accelscope;

TEST(EmbreeTracers, NamesFollowTheBuildAndRefuseUnknownOnes) {
    const std::vector<std::string> names = EmbreeTracers::names();
    EXPECT_EQ(names.empty(), !embree_available());
    for (const std::string& n : names) EXPECT_EQ(EmbreeTracers::unavailable(n), "") << n;
    const Scene scene = make_default_scene();
    EmbreeTracers tracers(scene);
    std::string error;
    EXPECT_EQ(tracers.get("simd", error), nullptr);
    EXPECT_NE(error.find("'simd' is not an Embree tracer"), std::string::npos) << error;
    if (!embree_available()) {
        EXPECT_EQ(tracers.get("embree", error), nullptr);
        EXPECT_NE(error.find("no Embree"), std::string::npos) << error;
    }
}

TEST(EmbreeTracers, TraceThePictureOurKernelsTrace) {
    if (!embree_available()) GTEST_SKIP() << "this build has no Embree";
    const Scene scene = make_default_scene();
    AccelBuildParams params;
    params.kind = StructureKind::Bvh8;
    const Accel accel = build_accel(scene, params);
    RenderSettings s;
    s.mode = RenderMode::PrimId;
    s.width = 240;
    s.height = 150;
    s.camera = Camera::benchmark(scene.bounds);
    s.traversal = Traversal::Bvh8Simd;
    const RenderResult ours = render(scene, accel, s);
    EmbreeTracers tracers(scene);
    for (const std::string& name : EmbreeTracers::names()) {
        std::string error;
        const std::shared_ptr<const ExternalTracer> t = tracers.get(name, error);
        ASSERT_NE(t, nullptr) << error;
        EXPECT_NE(t->kernel().find(name == "embree8" ? "rtcIntersect8" : "rtcIntersect1"),
                  std::string::npos);
        const RenderResult theirs = render(scene, *t, s);
        ASSERT_TRUE(theirs.complete);
        size_t differ = 0;
        for (size_t i = 0; i < ours.image.pixels.size(); ++i)
            differ += !(ours.image.pixels[i] == theirs.image.pixels[i]);
        EXPECT_LE(differ, ours.image.pixels.size() / 500) << name;  // 0.2%: edge ties
        EXPECT_GT(theirs.hits, theirs.rays / 10) << name;
        EXPECT_EQ(theirs.rays, ours.rays);
    }
    EXPECT_TRUE(tracers.built());
    EXPECT_GT(tracers.build_seconds(), 0.0);
}
