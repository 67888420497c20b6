// `accelscope view --replay ...`: the BHH13 optimisation replay in headless screenshots. Moving the
// replay position changes the highlighted boxes in the 3D view (the removed node, the candidates
// of the search, the chosen sibling and new parent); the report line names the recording and the
// step. Holds the x_display ctest lock with the other app tests.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "view_screenshot.h"

using namespace accelscope::test;

namespace {

const std::string kCommon = "view --headless --no-settings --width 1280 --height 800 --replay ";

const std::regex kLine(R"(replay     (\d+) events \((\d+) bytes\), step (\d+): ([a-z_]+))");

}  // namespace

TEST(CliViewReplay, MovingThePositionChangesTheHighlightedBoxes) {
    TempDir dir;
    const auto early = dir / "early.png", later = dir / "later.png", end = dir / "end.png";
    // Early in the first update (large boxes near the root): the first insertion, then the second
    // search.
    const RunResult re =
        run_accelscope(kCommon + "--replay-position 7 --screenshot " + quoted(early));
    if (no_egl(re)) GTEST_SKIP() << "no EGL surfaceless context here: " << re.output;
    const RunResult rl =
        run_accelscope(kCommon + "--replay-position 40 --screenshot " + quoted(later));
    const RunResult rend = run_accelscope(kCommon + "--screenshot " + quoted(end));
    for (const RunResult* r : {&re, &rl, &rend}) {
        ASSERT_EQ(r->exit_code, 0) << r->output;
        EXPECT_NE(r->output.find("gl errors  0"), std::string::npos) << r->output;
    }
    std::smatch me, ml, mend;
    ASSERT_TRUE(std::regex_search(re.output, me, kLine)) << re.output;
    ASSERT_TRUE(std::regex_search(rl.output, ml, kLine)) << rl.output;
    ASSERT_TRUE(std::regex_search(rend.output, mend, kLine)) << rend.output;
    EXPECT_EQ(std::stoull(me[2].str()), 16 * std::stoull(me[1].str())) << "16 bytes per event";
    EXPECT_GT(std::stoull(me[1].str()), 40u);
    EXPECT_EQ(me[3].str(), "7");
    EXPECT_EQ(ml[3].str(), "40");
    EXPECT_EQ(me[1].str(), ml[1].str()) << "the same recording (deterministic)";
    EXPECT_EQ(mend[3].str(), mend[1].str()) << "without --replay-position the replay is at the end";
    EXPECT_EQ(mend[4].str(), "tree_cost") << "the stream ends with the last pass's cost";
    EXPECT_NE(re.output.find(", cost "), std::string::npos);
    const Png a = load_png(early), b = load_png(later), c = load_png(end);
    ASSERT_EQ(a.w, 1280);
    ASSERT_EQ(b.h, 800);
    ASSERT_EQ(c.w, 1280);
    EXPECT_GT(view_difference(a, b), 50u) << "the 3D view shows other highlighted boxes";
    EXPECT_GT(view_difference(b, c), 50u) << "at the end (a pass end) no search is highlighted";
}

TEST(CliViewReplay, BadReplayOptionsAreUsageErrors) {
    const RunResult garbled = run_accelscope(kCommon + "--replay-position soon");
    EXPECT_EQ(garbled.exit_code, 2) << garbled.output;
    EXPECT_NE(garbled.output.find(
                  "--replay-position: 'soon' is neither a non-negative integer nor 'end'"),
              std::string::npos)
        << garbled.output;
    const RunResult negative = run_accelscope(kCommon + "--replay-position -3");
    EXPECT_EQ(negative.exit_code, 2) << negative.output;
    const RunResult alone = run_accelscope("view --headless --no-settings --replay-position 5");
    EXPECT_EQ(alone.exit_code, 2) << alone.output;
    EXPECT_NE(alone.output.find("--replay"), std::string::npos) << alone.output;
}
