// Exporting a step range (issue 19, app/explorer/step_export.h): `view --stepper-pixel ... --export
// OUT.gif --export DIR --export-from N --export-to M --export-of view|diagram|both` writes an
// animated GIF that decodes (giflib) to M - N + 1 frames of the captured size, looping, and the
// same frames as numbered PNGs; without a ray the replay's events are exported; a range beyond the
// recording or an unwritable path fails with a message.
#include <gtest/gtest.h>
#ifdef ACCELSCOPE_HAVE_GIF
#include <gif_lib.h>
#endif

#include <regex>

#include "cli_runner.h"
#include "view_screenshot.h"

using namespace accelscope::test;

namespace {

struct Gif {
    int frames = 0, width = 0, height = 0;
    bool loops = false;
};

// The frames of a GIF (giflib); a build without giflib writes none (its export says so), and the
// checks of the GIF are skipped.
Gif decode(const std::filesystem::path& p) {
    Gif g;
#ifdef ACCELSCOPE_HAVE_GIF
    int err = 0;
    GifFileType* f = DGifOpenFileName(p.string().c_str(), &err);
    if (!f) return g;
    if (DGifSlurp(f) == GIF_OK) {
        g.frames = f->ImageCount;
        g.width = f->SWidth;
        g.height = f->SHeight;
        // The looping block comes before the first image: giflib attaches it there.
        for (int i = 0; f->ImageCount > 0 && i < f->SavedImages[0].ExtensionBlockCount; ++i)
            g.loops |= f->SavedImages[0].ExtensionBlocks[i].Function == APPLICATION_EXT_FUNC_CODE;
        for (int i = 0; i < f->ImageCount; ++i) {
            EXPECT_EQ(f->SavedImages[i].ImageDesc.Width, g.width);
            EXPECT_EQ(f->SavedImages[i].ImageDesc.Height, g.height);
        }
    }
    DGifCloseFile(f, &err);
#else
    (void)p;
#endif
    return g;
}

#ifdef ACCELSCOPE_HAVE_GIF
constexpr bool kHaveGif = true;
#else
constexpr bool kHaveGif = false;
#endif

}  // namespace

TEST(CliExport, AStepRangeAsAGifAndNumberedPngs) {
    const TempDir dir;
    for (const char* of : {"view", "diagram", "both"}) {
        SCOPED_TRACE(of);
        const auto gif = dir / (std::string(of) + ".gif"), pngs = dir / of;
        const RunResult r = run_accelscope(
            std::string("view --no-settings --width 1280 --height 1000 --stepper-pixel 640,300 "
                        "--stepper-traversal stackless --export-from 2 --export-to 9 ") +
            (kHaveGif ? "--export " + quoted(gif) : std::string()) + " --export " + quoted(pngs) +
            " --export-of " + of);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find(std::string("export     8 steps 2..9 of the ") + of),
                  std::string::npos)
            << r.output;
        const Png first = load_png(pngs / "step-0002.png");
        EXPECT_GT(first.w, 100);
        if (kHaveGif) {
            const Gif g = decode(gif);
            EXPECT_EQ(g.frames, 8);
            EXPECT_TRUE(g.loops);
            EXPECT_EQ(g.width, first.w);
            EXPECT_EQ(g.height, first.h);
        }
        EXPECT_TRUE(std::filesystem::exists(pngs / "step-0009.png"));
        EXPECT_FALSE(std::filesystem::exists(pngs / "step-0010.png"));
        // The steps differ (the overlay and the diagram move with the position).
        EXPECT_GT(
            region_difference(first, load_png(pngs / "step-0009.png"), 0, 0, first.w, first.h), 0u);
    }
}

TEST(CliExport, TheReplaysEventsWithoutARayAndErrors) {
    const TempDir dir;
    const RunResult r = run_accelscope(
        "view procedural:sphere:2000 --no-settings --builder sweep-sah --replay --export " +
        quoted(dir / "r") + (kHaveGif ? " --export " + quoted(dir / "r.gif") : std::string()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(replay     (\d+) events)")))
        << r.output;
    const int frames = std::stoi(m[1].str()) + 1;  // events 0..end
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "r"),
                            std::filesystem::directory_iterator()),
              frames);
    if (kHaveGif) {
        EXPECT_EQ(decode(dir / "r.gif").frames, frames);
    } else {
        const RunResult no_gif =
            run_accelscope("view --no-settings --stepper-pixel 640,300 --export-to 2 --export " +
                           quoted(dir / "x.gif"));
        EXPECT_EQ(no_gif.exit_code, 1) << no_gif.output;
        EXPECT_NE(no_gif.output.find("has no GIF writer"), std::string::npos) << no_gif.output;
    }
    const RunResult beyond =
        run_accelscope("view --no-settings --stepper-pixel 640,300 --export-from 100000 --export " +
                       quoted(dir / "x.gif"));
    EXPECT_EQ(beyond.exit_code, 1) << beyond.output;
    EXPECT_NE(beyond.output.find("is beyond the last position"), std::string::npos)
        << beyond.output;
    const RunResult unwritable = run_accelscope(
        "view --no-settings --stepper-pixel 640,300 --export-to 2 --export /proc/no/x.gif");
    EXPECT_EQ(unwritable.exit_code, 1) << unwritable.output;
    EXPECT_NE(unwritable.output.find("/proc/no/x.gif"), std::string::npos) << unwritable.output;
}
