// `accelscope view --select-node N` and `--raytrace MODE`: the selection and the ray-traced view
// in headless screenshots. Holds the x_display ctest lock with the other app tests.
#include <gtest/gtest.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <stb_image.h>
#pragma GCC diagnostic pop

#include <cstring>
#include <vector>

#include "cli_runner.h"

using namespace accelscope::test;

namespace {

std::vector<uint32_t> pixels(const std::filesystem::path& p) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(p.string().c_str(), &w, &h, &channels, 4);
    std::vector<uint32_t> out;
    if (!data) return out;
    out.resize(size_t(w) * size_t(h));
    std::memcpy(out.data(), data, out.size() * 4);
    stbi_image_free(data);
    return out;
}

bool no_egl(const RunResult& r) {
    return r.exit_code == 1 && r.output.find("EGL") != std::string::npos;
}

TEST(CliViewInspection, SelectedNodeChangesTheScreenshotAndIsReported) {
    TempDir dir;
    const auto a = dir / "a.png", b = dir / "b.png";
    const std::string common =
        "view --headless --width 640 --height 400 --depth-max 5 --screenshot ";
    const RunResult ra = run_accelscope(common + quoted(a));
    if (no_egl(ra)) GTEST_SKIP() << "no EGL surfaceless context here: " << ra.output;
    const RunResult rb = run_accelscope(common + quoted(b) + " --select-node 1");
    ASSERT_EQ(ra.exit_code, 0) << ra.output;
    ASSERT_EQ(rb.exit_code, 0) << rb.output;
    EXPECT_EQ(ra.output.find("selected   node"), std::string::npos) << ra.output;
    EXPECT_NE(rb.output.find("selected   node 1: inner, depth 1"), std::string::npos) << rb.output;
    EXPECT_NE(rb.output.find("gl errors  0"), std::string::npos) << rb.output;
    EXPECT_NE(pixels(a), pixels(b));
}

TEST(CliViewInspection, RaytracedViewShowsTheCpuImage) {
    TempDir dir;
    const auto raster = dir / "raster.png", traced = dir / "traced.png";
    const std::string common = "view --headless --width 640 --height 400 --screenshot ";
    const RunResult ra = run_accelscope(common + quoted(raster));
    if (no_egl(ra)) GTEST_SKIP() << "no EGL surfaceless context here: " << ra.output;
    const RunResult rb = run_accelscope(common + quoted(traced) + " --raytrace box-tests");
    ASSERT_EQ(ra.exit_code, 0) << ra.output;
    ASSERT_EQ(rb.exit_code, 0) << rb.output;
    EXPECT_NE(rb.output.find("raytraced  box-tests, image shown"), std::string::npos) << rb.output;
    EXPECT_NE(rb.output.find("gl errors  0"), std::string::npos) << rb.output;
    EXPECT_NE(pixels(raster), pixels(traced));
}

TEST(CliViewInspection, UnknownRaytraceModeIsAUsageError) {
    const RunResult r = run_accelscope("view --headless --raytrace sparkly");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--raytrace: unknown mode 'sparkly'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("box-tests"), std::string::npos) << r.output;
}

}  // namespace

namespace {

TEST(CliViewInspection, OutOfRangeNodeSelectsNothingAndSaysSo) {
    const RunResult r =
        run_accelscope("view --headless --width 64 --height 64 --select-node 99999999");
    if (no_egl(r)) GTEST_SKIP() << "no EGL surfaceless context here: " << r.output;
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("--select-node 99999999: BVH binned-sah #1 has"), std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("selected   node"), std::string::npos) << r.output;
}

}  // namespace

// `view --tracer`: the tracer of the ray-traced view, a traversal of the structure's kind or
// Embree's; the screenshot is the same picture whichever traces it, the kernel is reported, and
// a heatmap with Embree says it is traced by our default traversal.
TEST(CliViewInspection, TracerSwitchKeepsThePictureAndNamesTheKernel) {
    TempDir dir;
    const std::string common =
        "view --headless --width 320 --height 200 --structure bvh8 "
        "--raytrace prim-id --hide-panels --screenshot ";
    const auto scalar = dir / "scalar.png", simd = dir / "simd.png";
    const RunResult rs = run_accelscope(common + quoted(scalar) + " --tracer scalar");
    if (no_egl(rs)) GTEST_SKIP() << "no EGL surfaceless context here: " << rs.output;
    ASSERT_EQ(rs.exit_code, 0) << rs.output;
    EXPECT_NE(rs.output.find("image shown, kernel scalar"), std::string::npos) << rs.output;
    const RunResult rv = run_accelscope(common + quoted(simd) + " --tracer simd --isa scalar");
    ASSERT_EQ(rv.exit_code, 0) << rv.output;
    EXPECT_EQ(pixels(scalar), pixels(simd));
    const RunResult bad = run_accelscope("view --headless --structure kdtree --tracer simd");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("'simd' is not a tracer of --structure kdtree"), std::string::npos)
        << bad.output;
    const RunResult embree = run_accelscope(common + quoted(dir / "e.png") + " --tracer embree");
    if (embree.output.find("this build has no Embree") != std::string::npos) {
        EXPECT_EQ(embree.exit_code, 2);
        return;
    }
    ASSERT_EQ(embree.exit_code, 0) << embree.output;
    EXPECT_NE(embree.output.find("kernel embree rtcIntersect1"), std::string::npos)
        << embree.output;
    const RunResult heat = run_accelscope(
        "view --headless --width 320 --height 200 --raytrace box-tests --tracer embree");
    ASSERT_EQ(heat.exit_code, 0) << heat.output;
    EXPECT_NE(heat.output.find("Embree reports no test counts: this heatmap is traced with stack"),
              std::string::npos)
        << heat.output;
}
