// `accelscope view --hybrid R [--hybrid-verify]`: the Hybrid panel's HKH11 decision in a headless
// run: the report gives the prediction and, verified, the measured totals; the panel draws its
// plot; bad R is a usage error. Holds the x_display ctest lock with the other app tests.
#include <gtest/gtest.h>

#include <regex>

#include "cli_runner.h"

using namespace accelscope::test;

namespace {
bool no_egl(const RunResult& r) {
    return r.exit_code == 1 && r.output.find("EGL") != std::string::npos;
}
}  // namespace

TEST(CliViewHybrid, DecisionIsReportedAndVerified) {
    TempDir dir;
    const std::string common =
        "view procedural:teapot-stadium:20000 --headless --no-settings --frames 3 ";
    const RunResult r = run_accelscope(common + "--hybrid 1e4 --hybrid-verify --screenshot " +
                                       quoted(dir / "h.png"));
    if (no_egl(r)) GTEST_SKIP() << "no EGL surfaceless context here: " << r.output;
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::regex line(
        R"(hybrid     R 1e\+04: predicted grid ([0-9.e+-]+) s, hierarchy ([0-9.e+-]+) s, )"
        R"(R\* ([^,]+), choice (grid|hierarchy); )"
        R"(measured grid ([0-9.e+-]+) s, hierarchy ([0-9.e+-]+) s, best (grid|hierarchy))");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, line)) << r.output;
    for (int i : {1, 2, 5, 6}) EXPECT_GT(std::stod(m[i].str()), 0.0) << m[i].str();
    EXPECT_NE(r.output.find("gl errors  0"), std::string::npos) << r.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "h.png"));
    // Without --hybrid no decision is made.
    const RunResult none = run_accelscope(common);
    ASSERT_EQ(none.exit_code, 0) << none.output;
    EXPECT_EQ(none.output.find("hybrid     "), std::string::npos) << none.output;
}

TEST(CliViewHybrid, RaysOutOfRangeAndVerifyAloneAreUsageErrors) {
    const RunResult low = run_accelscope("view --headless --no-settings --hybrid 5");
    EXPECT_EQ(low.exit_code, 2) << low.output;
    EXPECT_NE(low.output.find("--hybrid"), std::string::npos) << low.output;
    const RunResult alone = run_accelscope("view --headless --no-settings --hybrid-verify");
    EXPECT_EQ(alone.exit_code, 2) << alone.output;
}
