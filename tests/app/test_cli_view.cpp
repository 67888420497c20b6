// `accelscope view`: the explorer's frames saved as PNG, headless through EGL and in a real window
// under Xvfb when xvfb-run is installed. These tests hold the x_display ctest lock
// (tests/CMakeLists).
#include <gtest/gtest.h>

#include <regex>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <stb_image.h>
#pragma GCC diagnostic pop

#include <cstdlib>
#include <cstring>
#include <set>

#include "cli_runner.h"
#include "xvfb_run.h"

using namespace accelscope::test;

namespace {

struct Png {
    int width = 0, height = 0;
    std::set<uint32_t> colours;  // distinct RGBA values
};

Png read_png(const std::filesystem::path& p) {
    Png png;
    int channels = 0;
    unsigned char* data = stbi_load(p.string().c_str(), &png.width, &png.height, &channels, 4);
    if (!data) return png;
    for (int i = 0; i < png.width * png.height; ++i) {
        uint32_t c;
        std::memcpy(&c, data + 4 * i, 4);
        png.colours.insert(c);
    }
    stbi_image_free(data);
    return png;
}

void expect_explorer_frame(const RunResult& r, const std::filesystem::path& png_path) {
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("gl errors  0"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("frames     3"), std::string::npos) << r.output;
    const Png png = read_png(png_path);
    EXPECT_EQ(png.width, 640);
    EXPECT_EQ(png.height, 400);
    // Mesh shading, box colours, panels: far from a uniform image.
    EXPECT_GT(png.colours.size(), 50u);
}

std::string exe() { return quoted(accelscope_exe()); }

bool have_xvfb() { return have_program("xvfb-run"); }

TEST(CliView, HeadlessScreenshot) {
    TempDir dir;
    const auto out = dir / "out.png";
    const RunResult r = run_accelscope(
        args("view --headless --frames 3 --width 640 --height 400 --screenshot", quoted(out)));
    if (r.exit_code == 1 && r.output.find("EGL") != std::string::npos)
        GTEST_SKIP() << "no EGL surfaceless context here: " << r.output;
    expect_explorer_frame(r, out);
    EXPECT_NE(r.output.find("headless EGL"), std::string::npos) << r.output;
}

TEST(CliView, DepthRangeChangesTheScreenshot) {
    TempDir dir;
    const auto a = dir / "a.png", b = dir / "b.png";
    const RunResult ra = run_accelscope(
        args("view --headless --width 320 --height 200 --depth-max 0 --screenshot", quoted(a)));
    if (ra.exit_code == 1 && ra.output.find("EGL") != std::string::npos)
        GTEST_SKIP() << "no EGL surfaceless context here: " << ra.output;
    const RunResult rb = run_accelscope(
        args("view --headless --width 320 --height 200 --depth-max 8 --leaves-only --screenshot",
             quoted(b)));
    ASSERT_EQ(ra.exit_code, 0) << ra.output;
    ASSERT_EQ(rb.exit_code, 0) << rb.output;
    EXPECT_NE(ra.output.find("boxes      1 drawn"), std::string::npos) << ra.output;
    EXPECT_NE(read_png(a).colours, read_png(b).colours);
}

TEST(CliView, WindowScreenshotUnderXvfb) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed: the windowed path is not tested";
    TempDir dir;
    const auto out = dir / "out.png";
    const RunResult r = run_shell(
        args(xvfb_run("-screen 0 1280x800x24"), with_preload() + exe(),
             "view --no-settings --frames 3 --width 640 --height 400 --screenshot", quoted(out)));
    expect_explorer_frame(r, out);
    EXPECT_NE(r.output.find("GLFW window"), std::string::npos) << r.output;
}

TEST(CliView, NoDisplayIsAClearError) {
    const RunResult r = run_shell(args("env -u DISPLAY", exe(), "view"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("no display (DISPLAY is not set)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--headless"), std::string::npos) << r.output;
}

TEST(CliView, BuildSeveralStructuresFirstActive) {
    TempDir dir;
    const auto a = dir / "a.png", b = dir / "b.png";
    const RunResult ra = run_accelscope(args(
        "view --headless --width 640 --height 400 --build binned-sah,median-spatial --screenshot",
        quoted(a)));
    if (ra.exit_code == 1 && ra.output.find("EGL") != std::string::npos)
        GTEST_SKIP() << "no EGL surfaceless context here: " << ra.output;
    expect_explorer_frame(ra, a);
    EXPECT_NE(ra.output.find("structures 2, active BVH binned-sah #1"), std::string::npos)
        << ra.output;
    // The other one active: other boxes, other statistics.
    const RunResult rb = run_accelscope(args(
        "view --headless --width 640 --height 400 --build median-spatial,binned-sah --screenshot",
        quoted(b)));
    ASSERT_EQ(rb.exit_code, 0) << rb.output;
    EXPECT_NE(rb.output.find("structures 2, active BVH median-spatial #1"), std::string::npos)
        << rb.output;
    EXPECT_NE(read_png(a).colours, read_png(b).colours);
}

TEST(CliView, UnknownBuildIsAUsageError) {
    const RunResult r = run_accelscope("view --headless --build binned-sah,quadtree");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("unknown builder 'quadtree'"), std::string::npos) << r.output;
}

TEST(CliView, InvertedDepthRangeIsAUsageError) {
    const RunResult r = run_accelscope("view --headless --depth-min 5 --depth-max 2");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("depth-min = 5"), std::string::npos) << r.output;
}

TEST(CliView, MeasureRebuildSeesTheAutoRebuiltStructureOnScreen) {
    const RunResult r = run_accelscope(
        "view procedural:sphere:3000 --headless --no-settings --width 320 --height 200 "
        "--measure-rebuild");  // no --frames: headless runs until the rebuild is seen
    if (r.exit_code == 1 && r.output.find("EGL") != std::string::npos) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::regex line(
        R"(rebuild    K_T change to the rebuilt structure on screen: ([0-9.]+) s)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, line)) << r.output;
    // Not before the auto-rebuild delay has passed.
    EXPECT_GE(std::stod(m[1].str()), 0.25) << r.output;
    EXPECT_NE(r.output.find("structures 1"), std::string::npos)
        << "the rebuild replaces the active structure";
}

}  // namespace

// The 3D view is the rectangle the panel columns and the bottom strip leave: at least half of a
// 1280x800 and of a 1920x1080 window with the default panels; --hide-panels (Tab) gives it all.
TEST(CliView, TheViewIsAtLeastHalfTheWindowAndAllOfItWithHiddenPanels) {
    const std::regex layout_line(
        R"(layout +3D view (\d+) x (\d+) at \((\d+), (\d+)\) of (\d+) x (\d+))");
    for (auto [w, h] : {std::pair{1280, 800}, std::pair{1920, 1080}}) {
        for (bool hide : {false, true}) {
            SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + (hide ? " hidden" : ""));
            const RunResult r = run_accelscope(
                "view procedural:default --headless --frames 2 --no-settings --width " +
                std::to_string(w) + " --height " + std::to_string(h) +
                (hide ? " --hide-panels" : ""));
            if (r.exit_code == 1 && r.output.find("EGL") != std::string::npos)
                GTEST_SKIP() << r.output;
            ASSERT_EQ(r.exit_code, 0) << r.output;
            std::smatch m;
            ASSERT_TRUE(std::regex_search(r.output, m, layout_line)) << r.output;
            const double vw = std::stod(m[1]), vh = std::stod(m[2]);
            EXPECT_EQ(std::stoi(m[5]), w);
            EXPECT_EQ(std::stoi(m[6]), h);
            if (hide) {
                EXPECT_EQ(vw * vh, double(w) * h) << r.output;
                EXPECT_NE(r.output.find("panels hidden"), std::string::npos) << r.output;
            } else {
                EXPECT_GE(vw * vh / (double(w) * h), 0.5) << r.output;
                EXPECT_LT(vw * vh, double(w) * h) << "the panels take no room: " << r.output;
            }
        }
    }
}
