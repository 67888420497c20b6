// The ray-plane diagram (issue 19): `view --stepper-pixel ... --stepper-diagram --diagram-svg FILE`
// writes the step's figure for a BVH (stackless), a kd-tree (TA_B^rec) and a grid (DDA) step: one
// polygon per box, voxel or cell the plane cuts (as many as the run reports), the interval's
// marks and the state lines naming the traversal; turning the plane changes the sections.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "cli_runner.h"

using namespace accelscope::test;

namespace {

size_t count_of(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(CliDiagram, BvhKdTreeAndGridStepsAsSvg) {
    const TempDir dir;
    for (const auto& [args, traversal] :
         {std::pair{"--stepper-traversal stackless --stepper-position 14", "stackless"},
          std::pair{"--structure kdtree --stepper-traversal recursive --stepper-position 9",
                    "recursive"},
          std::pair{"--structure grid --stepper-traversal dda --stepper-position 4", "dda"}}) {
        SCOPED_TRACE(args);
        std::string svgs[2];
        for (int turn = 0; turn < 2; ++turn) {
            const auto svg = dir / (turn ? "turned.svg" : "plain.svg");
            const RunResult r = run_accelscope(
                std::string("view --no-settings --headless --width 1400 --height 1100 "
                            "--stepper-pixel 700,300 --stepper-diagram ") +
                args + (turn ? " --diagram-angle 90" : "") + " --diagram-svg " + quoted(svg));
            ASSERT_EQ(r.exit_code, 0) << r.output;
            std::smatch m;
            ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(diagram    (\d+) sections)")))
                << r.output;
            const std::string text = read_text(svg);
            EXPECT_EQ(count_of(text, "<polygon"), std::stoul(m[1].str())) << text;
            EXPECT_GT(std::stoul(m[1].str()), 0u);
            std::string state = ">";
            state.append(traversal).append(": event ");
            EXPECT_NE(text.find(state), std::string::npos) << text;
            EXPECT_NE(text.find("t_min "), std::string::npos);
            EXPECT_EQ(text.rfind("<svg", 0), 0u);
            EXPECT_NE(text.find("</svg>"), std::string::npos);
            svgs[turn] = text;
        }
        EXPECT_NE(svgs[0], svgs[1]) << "a plane turned about the ray cuts the boxes elsewhere";
    }
    const RunResult bad = run_accelscope("view --headless --diagram-angle 400");
    EXPECT_EQ(bad.exit_code, 2);
}
