// The explorer driven through real X input events: `accelscope view` in a GLFW window under Xvfb,
// xdotool pressing keys and dragging the mouse as a person would (XTEST events through the X
// server, GLFW's callbacks, ImGui's input state, the explorer's handlers). Two quick F12 taps must
// give two screenshots (a tap shorter than a frame used to be lost: app/key_latch.h), the 3D view
// must not change without input, and a left drag over it must orbit the camera. Skips without
// xvfb-run or xdotool (scripts/install-deps.sh installs xdotool where the archive has it).
#include <gtest/gtest.h>

#include <fstream>

#include "cli_runner.h"
#include "view_screenshot.h"

using namespace accelscope::test;

namespace {

// The input session, run inside xvfb-run: waits for the window, then for each screenshot file
// before the next step, so it does not depend on the frame rate; the explorer is killed at the end
// (it runs until its window closes).
constexpr const char* kScript = R"(#!/bin/bash
"$1" view procedural:sphere:3000 --no-settings --width 1280 --height 800 > app.log 2>&1 &
app=$!
win=$(timeout 60 xdotool search --sync --name '^accelscope') || { echo "no explorer window"; kill $app; exit 3; }
win=$(echo "$win" | head -1)
shot() {  # F12, then wait for the numbered screenshot
    xdotool key F12
    for i in $(seq 1 300); do [ -s "accelscope-screenshot-$1.png" ] && return 0; sleep 0.1; done
    echo "screenshot $1 not written"; return 1
}
xdotool mousemove --window "$win" 640 500; sleep 0.3
shot 1 && shot 2 || { kill $app; exit 4; }
xdotool mousedown 1; sleep 0.2
for x in 660 680 700 720 740 760; do xdotool mousemove --window "$win" $x 500; sleep 0.1; done
xdotool mouseup 1; sleep 0.3
shot 3 || { kill $app; exit 5; }
kill $app
echo "input session done"
)";

TEST(CliViewXInput, KeysAndMouseDragReachTheExplorer) {
    if (!have_program("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
    if (!have_program("xdotool"))
        GTEST_SKIP() << "xdotool is not installed: real X input is not tested";
    TempDir dir;
    { std::ofstream(dir / "session.sh") << kScript; }
    const RunResult r = run_shell(args("cd", quoted(dir.path()),
                                       "&& timeout 180 xvfb-run -a -s '-screen 0 1280x800x24'",
                                       "bash session.sh", quoted(accelscope_exe())));
    std::string log;
    {
        std::ifstream in(dir / "app.log");
        log.assign(std::istreambuf_iterator<char>(in), {});
    }
    ASSERT_NE(r.output.find("input session done"), std::string::npos) << r.output << "\napp:\n"
                                                                      << log;
    const Png a = load_png(dir / "accelscope-screenshot-1.png");
    const Png b = load_png(dir / "accelscope-screenshot-2.png");
    const Png c = load_png(dir / "accelscope-screenshot-3.png");
    ASSERT_EQ(a.w, 1280);
    ASSERT_EQ(a.h, 800);
    ASSERT_EQ(b.w, 1280);
    ASSERT_EQ(c.w, 1280);
    // The 3D view between the panels (left column, node inspector, statistics, bottom row).
    const auto view = [](const Png& x, const Png& y) {
        return region_difference(x, y, 350, 380, 980, 590);
    };
    EXPECT_EQ(view(a, b), 0u) << "the 3D view changed without input";
    EXPECT_GT(view(b, c), 5000u) << "the drag did not orbit the camera";
}

}  // namespace
