// `accelscope view --structure kdtree|grid`: the kd-tree (split planes and leaf voxels) and the
// grid (non-empty cells) are built at start-up and drawn where the mesh is, differently from the
// BVH's boxes; the selection and the summary name the kind; the BHH13 replay refuses a kd-tree; the
// stepper steps through the active kd-tree. Skips without EGL surfaceless. Holds the x_display
// ctest lock with the other app tests.
#include <algorithm>
#include <string>

#include "view_screenshot.h"

using namespace accelscope::test;

namespace {

// A window around the middle of the 3D view (where the default camera puts the scene), at 1280 x
// 800.
size_t centre_difference(const Png& a, const Png& b) {
    return region_difference(a, b, 540, 300, 740, 500);
}

// Pixels of that window far from grey: the overlay's viridis colours (the mesh is shaded grey).
size_t coloured_pixels(const Png& a) {
    size_t n = 0;
    for (int y = 300; y < 500; ++y)
        for (int x = 540; x < 740; ++x) {
            const unsigned char* p = &a.rgba[(size_t(y) * size_t(a.w) + size_t(x)) * 4];
            n += std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60;
        }
    return n;
}

TEST(CliViewStructures, KdTreeAndGridAreDrawnWhereTheMeshIs) {
    TempDir dir;
    const auto bvh = dir / "bvh.png", kd = dir / "kd.png", grid = dir / "grid.png";
    const std::string common =
        "view procedural:sphere:5000 --headless --no-settings --depth-max 8 --screenshot ";
    const RunResult rb = run_accelscope(common + quoted(bvh));
    if (no_egl(rb)) GTEST_SKIP() << "no EGL surfaceless context here: " << rb.output;
    const RunResult rk = run_accelscope(common + quoted(kd) + " --structure kdtree");
    const RunResult rg = run_accelscope(common + quoted(grid) + " --structure grid --lambda 2");
    ASSERT_EQ(rb.exit_code, 0) << rb.output;
    ASSERT_EQ(rk.exit_code, 0) << rk.output;
    ASSERT_EQ(rg.exit_code, 0) << rg.output;
    EXPECT_NE(rk.output.find("kd-tree SAH of "), std::string::npos) << rk.output;
    EXPECT_NE(rk.output.find("active kd-tree SAH #1"), std::string::npos) << rk.output;
    EXPECT_NE(rg.output.find("grid of "), std::string::npos) << rg.output;
    EXPECT_NE(rg.output.find("active grid #1"), std::string::npos) << rg.output;
    for (const RunResult* r : {&rb, &rk, &rg})
        EXPECT_NE(r->output.find("gl errors  0"), std::string::npos) << r->output;

    const Png b = load_png(bvh), k = load_png(kd), g = load_png(grid);
    ASSERT_EQ(b.w, 1280);
    ASSERT_EQ(k.w, b.w);
    ASSERT_EQ(g.w, b.w);
    // Where the mesh is, each structure's boxes differ from the others'.
    EXPECT_GT(centre_difference(b, k), 2000u);
    EXPECT_GT(centre_difference(b, g), 2000u);
    EXPECT_GT(centre_difference(k, g), 2000u);
    // Over the mesh the boxes' map colours show (the shaded mesh and the background are grey).
    EXPECT_GT(coloured_pixels(k), 1000u);
    EXPECT_GT(coloured_pixels(g), 1000u);
}

TEST(CliViewStructures, SelectionAndReplayFollowTheKind) {
    const RunResult rk = run_accelscope(
        "view procedural:sphere:3000 --headless --no-settings --width 320 --height 200 --structure "
        "kdtree "
        "--select-node 1 --replay");
    if (no_egl(rk)) GTEST_SKIP() << "no EGL surfaceless context here: " << rk.output;
    ASSERT_EQ(rk.exit_code, 0) << rk.output;
    EXPECT_NE(rk.output.find("selected   kd node 1: "), std::string::npos) << rk.output;
    EXPECT_NE(rk.output.find("replay: the active structure is a kd-tree; BHH13 optimises BVHs"),
              std::string::npos)
        << rk.output;
    const RunResult rg = run_accelscope(
        "view procedural:sphere:3000 --headless --no-settings --width 320 --height 200 --structure "
        "grid --select-node 0");
    ASSERT_EQ(rg.exit_code, 0) << rg.output;
    EXPECT_NE(rg.output.find("selected   grid cell 0 (0, 0, 0)"), std::string::npos) << rg.output;
    EXPECT_NE(rg.output.find("gl errors  0"), std::string::npos) << rg.output;
}

TEST(CliViewStructures, StepperStepsThroughTheActiveKdTree) {
    const std::string common =
        "view procedural:sphere:3000 --headless --no-settings --width 320 --height 200 "
        "--stepper-pixel 160,100 ";
    const RunResult rk =
        run_accelscope(common + "--structure kdtree --stepper-traversal recursive");
    if (no_egl(rk)) GTEST_SKIP() << "no EGL surfaceless context here: " << rk.output;
    ASSERT_EQ(rk.exit_code, 0) << rk.output;
    EXPECT_NE(rk.output.find("stepper    recursive, event "), std::string::npos) << rk.output;
    EXPECT_NE(rk.output.find(", hit prim "), std::string::npos) << rk.output;
    // A BVH traversal with a grid active: nothing to step through (the panel says why).
    const RunResult rg = run_accelscope(common + "--structure grid --stepper-traversal stackless");
    ASSERT_EQ(rg.exit_code, 0) << rg.output;
    EXPECT_EQ(rg.output.find("stepper    "), std::string::npos) << rg.output;
    EXPECT_NE(rg.output.find("gl errors  0"), std::string::npos) << rg.output;
}

TEST(CliViewStructures, RaytracedViewRendersTheActiveKind) {
    for (const char* kind : {"kdtree", "grid"}) {
        const RunResult r = run_accelscope(
            std::string("view procedural:sphere:3000 --headless --no-settings --width 320 "
                        "--height 200 --raytrace prim-tests --structure ") +
            kind);
        if (no_egl(r)) GTEST_SKIP() << "no EGL surfaceless context here: " << r.output;
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find("raytraced  prim-tests, image shown"), std::string::npos)
            << kind << r.output;
    }
}

TEST(CliViewStructures, BadKindParameterIsAUsageError) {
    const RunResult r =
        run_accelscope("view --headless --no-settings --structure kdtree --empty-bonus 3");
    EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
