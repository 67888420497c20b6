// `accelscope view --stepper-pixel X,Y ...`: the traversal stepper in headless screenshots.
// Stepping moves the highlighted node and the ray segment in the 3D view; side by side, stack-less
// against stack-axis reports identical test sequences (HDW11) and against the distance-ordered
// stack traversal a difference. Holds the x_display ctest lock with the other app tests.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "view_screenshot.h"

using namespace accelscope::test;

namespace {

constexpr int kW = 1280, kH = 800;

const std::string kCommon =
    "view --headless --no-settings --width 1280 --height 800 --stepper-pixel 640,400 "
    "--stepper-orbit 40 ";

}  // namespace

TEST(CliViewStepper, SteppingMovesTheHighlightedNodeInTheView) {
    TempDir dir;
    const auto early = dir / "early.png", late = dir / "late.png", end = dir / "end.png";
    const RunResult re =
        run_accelscope(kCommon + "--stepper-position 6 --screenshot " + quoted(early));
    if (no_egl(re)) GTEST_SKIP() << "no EGL surfaceless context here: " << re.output;
    const RunResult rl =
        run_accelscope(kCommon + "--stepper-position 30 --screenshot " + quoted(late));
    const RunResult rend = run_accelscope(kCommon + "--screenshot " + quoted(end));
    for (const RunResult* r : {&re, &rl, &rend}) {
        ASSERT_EQ(r->exit_code, 0) << r->output;
        EXPECT_NE(r->output.find("gl errors  0"), std::string::npos) << r->output;
    }
    // The report names the position and the node the traversal is at.
    const std::regex line(R"(stepper    stackless, event (\d+) of (\d+): node (\d+))");
    std::smatch me, ml, mend;
    ASSERT_TRUE(std::regex_search(re.output, me, line)) << re.output;
    ASSERT_TRUE(std::regex_search(rl.output, ml, line)) << rl.output;
    ASSERT_TRUE(std::regex_search(rend.output, mend, line)) << rend.output;
    EXPECT_EQ(me[1].str(), "6");
    EXPECT_EQ(ml[1].str(), "30");
    EXPECT_EQ(mend[1].str(), mend[2].str())
        << "without --stepper-position the stepper is at the end";
    EXPECT_NE(me[3].str(), ml[3].str()) << "a different node after 24 more events";
    // The stack-less traversal ends where it started: climbing back to the root.
    EXPECT_NE(rend.output.find("node 0 (fromChild)"), std::string::npos) << rend.output;
    const Png a = load_png(early), b = load_png(late), c = load_png(end);
    ASSERT_EQ(a.w, kW);
    ASSERT_EQ(b.h, kH);
    EXPECT_GT(view_difference(a, b), 50u) << "the 3D view shows other highlighted boxes";
    EXPECT_GT(view_difference(b, c), 50u);
}

TEST(CliViewStepper, SideBySideReportsIdenticalTestSequencesForStackAxis) {
    TempDir dir;
    const RunResult axis = run_accelscope(kCommon + "--stepper-compare stack-axis --screenshot " +
                                          quoted(dir / "a.png"));
    if (no_egl(axis)) GTEST_SKIP() << "no EGL surfaceless context here: " << axis.output;
    ASSERT_EQ(axis.exit_code, 0) << axis.output;
    EXPECT_NE(axis.output.find("compare    stackless vs stack-axis: test sequences identical"),
              std::string::npos)
        << axis.output;
    const RunResult stack =
        run_accelscope(kCommon + "--stepper-compare stack --screenshot " + quoted(dir / "b.png"));
    ASSERT_EQ(stack.exit_code, 0) << stack.output;
    // The distance-ordered traversal tests both child boxes at the parent: another sequence.
    EXPECT_NE(stack.output.find("compare    stackless vs stack: test sequences differ"),
              std::string::npos)
        << stack.output;
}

TEST(CliViewStepper, BadStepperOptionsAreUsageErrors) {
    const RunResult outside =
        run_accelscope("view --headless --no-settings --stepper-pixel 5000,3");
    EXPECT_EQ(outside.exit_code, 2) << outside.output;
    EXPECT_NE(outside.output.find("--stepper-pixel: 5000,3 lies outside the 1280 x 800 view"),
              std::string::npos)
        << outside.output;
    const RunResult garbled = run_accelscope("view --headless --no-settings --stepper-pixel 12");
    EXPECT_EQ(garbled.exit_code, 2) << garbled.output;
    EXPECT_NE(garbled.output.find("is not X,Y"), std::string::npos) << garbled.output;
    const RunResult alone =
        run_accelscope("view --headless --no-settings --stepper-traversal stack");
    EXPECT_EQ(alone.exit_code, 2) << alone.output;
    EXPECT_NE(alone.output.find("--stepper-pixel"), std::string::npos) << alone.output;
    const RunResult unknown = run_accelscope(
        "view --headless --no-settings --stepper-pixel 1,1 --stepper-traversal zigzag");
    EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
    const RunResult position =
        run_accelscope("view --headless --no-settings --stepper-pixel 1,1 --stepper-position soon");
    EXPECT_EQ(position.exit_code, 2) << position.output;
    EXPECT_NE(position.output.find("neither a non-negative integer nor 'end'"), std::string::npos)
        << position.output;
}

TEST(CliViewStepper, KdTreeAndGridTraversalsStepOnStructuresBuiltForTheStepper) {
    TempDir dir;
    const RunResult kd = run_accelscope(
        kCommon + "--stepper-traversal recursive --stepper-position 20 --screenshot " +
        quoted(dir / "kd.png"));
    if (no_egl(kd)) GTEST_SKIP() << "no EGL surfaceless context here: " << kd.output;
    ASSERT_EQ(kd.exit_code, 0) << kd.output;
    EXPECT_NE(kd.output.find("stepper    recursive, event 20 of"), std::string::npos) << kd.output;
    const RunResult grid = run_accelscope(kCommon + "--stepper-traversal dda --screenshot " +
                                          quoted(dir / "grid.png"));
    ASSERT_EQ(grid.exit_code, 0) << grid.output;
    EXPECT_NE(grid.output.find("stepper    dda, event"), std::string::npos) << grid.output;
    // Every structure finds the same closest hit for the ray.
    const RunResult bvh = run_accelscope(kCommon + "--screenshot " + quoted(dir / "bvh.png"));
    ASSERT_EQ(bvh.exit_code, 0) << bvh.output;
    const std::regex hit(R"(hit prim (\d+) t)");
    std::smatch mb, mg;
    ASSERT_TRUE(std::regex_search(bvh.output, mb, hit)) << bvh.output;
    ASSERT_TRUE(std::regex_search(grid.output, mg, hit)) << grid.output;
    EXPECT_EQ(mb[1].str(), mg[1].str());
    // The kd-tree's ropes against its recursive traversal, side by side.
    const RunResult ropes = run_accelscope(
        kCommon + "--stepper-traversal ropes --stepper-compare recursive --screenshot " +
        quoted(dir / "ropes.png"));
    ASSERT_EQ(ropes.exit_code, 0) << ropes.output;
    EXPECT_NE(ropes.output.find("compare    ropes vs recursive"), std::string::npos)
        << ropes.output;
    const Png a = load_png(dir / "kd.png"), b = load_png(dir / "grid.png");
    EXPECT_GT(view_difference(a, b), 50u) << "kd voxels and grid cells are drawn differently";
}
