// `accelscope view --replay --replay-source incremental` and `--stream-preview`: the BHH15
// incremental build view and the streaming preview in headless screenshots. The report lines
// count the triangles inserted at the replay position and the chunks streamed; the 3D view shows
// more of the scene as insertion goes on. Holds the x_display ctest lock with the other app tests.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "view_screenshot.h"

using namespace accelscope::test;

namespace {

const std::string kCommon = "view --headless --no-settings --width 1280 --height 800 ";

const std::regex kBuildLine(
    R"(replay     BHH15 build: (\d+) of (\d+) triangles inserted, global update (\S+) of (\d+))");
const std::regex kStreamLine(
    R"(stream     (\d+) of (\d+) triangles inserted, (\d+) of (\d+) chunks, ([a-z]+))");

}  // namespace

TEST(CliViewIncremental, TheReplayedBuildGrowsTheTree) {
    TempDir dir;
    const auto early = dir / "early.png", end = dir / "end.png";
    const RunResult re =
        run_accelscope(kCommon +
                       "--replay --replay-source incremental --replay-position 3000 "
                       "--screenshot " +
                       quoted(early));
    if (no_egl(re)) GTEST_SKIP() << "no EGL surfaceless context here: " << re.output;
    const RunResult rend = run_accelscope(
        kCommon + "--replay --replay-source incremental --screenshot " + quoted(end));
    for (const RunResult* r : {&re, &rend}) {
        ASSERT_EQ(r->exit_code, 0) << r->output;
        EXPECT_NE(r->output.find("gl errors  0"), std::string::npos) << r->output;
    }
    std::smatch me, mend;
    ASSERT_TRUE(std::regex_search(re.output, me, kBuildLine)) << re.output;
    ASSERT_TRUE(std::regex_search(rend.output, mend, kBuildLine)) << rend.output;
    const unsigned long long total = std::stoull(me[2].str());
    EXPECT_GT(total, 100u);
    EXPECT_GT(std::stoull(me[1].str()), 0u);
    EXPECT_LT(std::stoull(me[1].str()), total) << "early: part of the scene inserted";
    EXPECT_EQ(std::stoull(mend[1].str()), total) << "at the end every triangle is in the tree";
    EXPECT_GE(std::stoull(mend[4].str()), 1u) << "at least the final global update";
    EXPECT_EQ(mend[3].str(), "-") << "at the end the final global update is complete";
    EXPECT_GT(view_difference(load_png(early), load_png(end)), 500u)
        << "the inserted triangles are drawn, the rest ghosted";
}

TEST(CliViewIncremental, TheStreamingPreviewRendersThePartialTree) {
    TempDir dir;
    const auto part = dir / "part.png", whole = dir / "whole.png";
    const std::string stream = "--stream-preview --stream-chunks 16 --stream-delay 0 ";
    const RunResult rp =
        run_accelscope(kCommon + stream + "--stream-stop-after 3 --screenshot " + quoted(part));
    if (no_egl(rp)) GTEST_SKIP() << "no EGL surfaceless context here: " << rp.output;
    const RunResult rw = run_accelscope(kCommon + stream + "--screenshot " + quoted(whole));
    for (const RunResult* r : {&rp, &rw}) {
        ASSERT_EQ(r->exit_code, 0) << r->output;
        EXPECT_NE(r->output.find("gl errors  0"), std::string::npos) << r->output;
    }
    std::smatch mp, mw;
    ASSERT_TRUE(std::regex_search(rp.output, mp, kStreamLine)) << rp.output;
    ASSERT_TRUE(std::regex_search(rw.output, mw, kStreamLine)) << rw.output;
    EXPECT_EQ(mp[3].str(), "3");
    EXPECT_EQ(mp[4].str(), "16");
    EXPECT_EQ(mp[5].str(), "stopped");
    const unsigned long long total = std::stoull(mw[2].str());
    EXPECT_EQ(std::stoull(mp[1].str()), total * 3 / 16) << "three of sixteen near-equal chunks";
    EXPECT_EQ(std::stoull(mw[1].str()), total);
    EXPECT_EQ(mw[5].str(), "finished");
    EXPECT_GT(view_difference(load_png(part), load_png(whole)), 500u)
        << "the preview of 3 chunks lacks the far part of the scene";
}

TEST(CliViewIncremental, BadOptionsAreUsageErrors) {
    for (const char* bad : {"--replay --replay-source sometimes",
                            "--stream-preview --stream-chunks 0", "--stream-chunks 8",
                            "--stream-preview --stream-delay -5", "--replay-source incremental"}) {
        const RunResult r = run_accelscope(kCommon + bad);
        EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
    }
}
