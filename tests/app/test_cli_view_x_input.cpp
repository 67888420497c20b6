// The explorer driven through real X input events: `accelscope view` in a GLFW window under Xvfb,
// xdotool pressing keys, typing and using the mouse as a person would (XTEST events through the X
// server, GLFW's callbacks, ImGui's input state, the explorer's handlers). Checked: two quick F12
// taps give two screenshots and an Enter typed into K_T closes the field (taps shorter than a frame
// used to be lost: app/explorer/key_latch.h); the 3D view does not change without input and a left
// drag orbits it; Build uses the typed K_T, and File > Quit ends the explorer normally. The clicks
// aim at the default docked layout of ui/layout.cpp at 1280 x 800. Skips without xvfb-run or
// xdotool (scripts/install-deps.sh installs xdotool where the archive has it).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "cli_runner.h"
#include "view_screenshot.h"
#include "xvfb_run.h"

using namespace accelscope::test;

namespace {

// The input session, run inside xvfb-run: waits for the window, then for each screenshot file
// before the next step, so it does not depend on the frame rate; the explorer is killed at the end
// (it runs until its window closes).
// The session's start: the explorer on a sphere, its window found, and the helpers (at: move the
// mouse, shot N: F12 and wait for screenshot N, fail: stop with a message).
constexpr const char* kSessionStart = R"(#!/bin/bash
LD_PRELOAD="$PRELOAD" "$1" view procedural:sphere:3000 --no-settings --width 1280 --height 800 > app.log 2>&1 &
app=$!
fail() { echo "$1"; kill $app 2> /dev/null; exit 3; }
win=$(timeout 60 xdotool search --sync --name '^accelscope') || fail "no explorer window"
win=$(echo "$win" | head -1)
at() { xdotool mousemove --window "$win" "$1" "$2"; sleep 0.3; }
shot() {  # F12, then wait for the numbered screenshot
    xdotool key F12
    for i in $(seq 1 300); do [ -s "accelscope-screenshot-$1.png" ] && return 0; sleep 0.1; done
    fail "screenshot $1 not written"
}
)";
// Its end: File > Quit, and the explorer's exit status.
constexpr const char* kSessionQuit = R"(at 25 10; xdotool click 1; sleep 0.5  # File
at 25 131; xdotool click 1  # File > Quit
for i in $(seq 1 300); do kill -0 $app 2> /dev/null || break; sleep 0.1; done
kill -0 $app 2> /dev/null && fail "File > Quit did not end the explorer"
wait $app
echo "explorer exit $?"
echo "input session done"
)";

// Runs the session script in `dir` under xvfb-run; the explorer's output goes to `log`.
RunResult run_session(const TempDir& dir, const std::string& script, std::string& log) {
    { std::ofstream(dir / "session.sh") << script; }
    const RunResult r = run_shell(
        args("cd", quoted(dir.path()),
             "&& PRELOAD=" + quoted(std::filesystem::path(preload_value())), "timeout 180",
             xvfb_run("-screen 0 1280x800x24"), "bash session.sh", quoted(accelscope_exe())));
    std::ifstream in(dir / "app.log");
    log.assign(std::istreambuf_iterator<char>(in), {});
    return r;
}

const std::string kScript = std::string(kSessionStart) + R"(at 640 500
shot 1
shot 2
xdotool mousedown 1; sleep 0.2
for x in 660 680 700 720 740 760; do xdotool mousemove --window "$win" $x 500; sleep 0.1; done
xdotool mouseup 1; sleep 0.3
shot 3
at 100 122  # Structure > K_T: a ctrl+click opens the field for typing
xdotool keydown ctrl; sleep 0.2; xdotool click 1; sleep 0.2; xdotool keyup ctrl; sleep 0.3
xdotool key ctrl+a; xdotool type --delay 50 "2.5"; xdotool key Return; sleep 0.3
at 640 500
shot 4  # F12 reaches the explorer only once Enter has closed the field
at 29 283; xdotool click 1; sleep 2  # Structure > Build
)" + kSessionQuit;

TEST(CliViewXInput, KeysTypingAndMouseReachTheExplorer) {
    if (!have_program("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
    if (!have_program("xdotool"))
        GTEST_SKIP() << "xdotool is not installed: real X input is not tested";
    TempDir dir;
    std::string log;
    const RunResult r = run_session(dir, kScript, log);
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
    // The structure Build made with the typed K_T is the active one when the explorer quits.
    EXPECT_NE(r.output.find("explorer exit 0"), std::string::npos) << r.output << "\napp:\n" << log;
    EXPECT_NE(log.find("structures 2, active BVH binned-sah #2"), std::string::npos) << log;
    const RunResult ref = run_accelscope("build procedural:sphere:3000 --kt 2.5");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(ref.output, m, std::regex(R"(nodes\s+(\d+))"))) << ref.output;
    EXPECT_NE(log.find("binned-sah BVH of " + m[1].str() + " nodes"), std::string::npos)
        << "K_T 2.5 gives " << m[1].str() << " nodes:\n"
        << log;
}

}  // namespace

// A teacher's lesson by hand (issue 19): File > Open lesson... and Enter on the path it offers
// (lesson.json); the explorer starts over on the lesson's scene, structure, ray and position with
// its note shown (F12); File > Save lesson... with a name typed writes it again, holding the same
// scene, structure, ray, traversals, position and notes; a lesson that is not there is named in
// the log and changes nothing.
const std::string kLessonScript = std::string(kSessionStart) + R"(sleep 1
at 25 10; xdotool click 1; sleep 1  # File
at 40 72; xdotool click 1; sleep 1  # File > Open lesson... (the dialog offers lesson.json)
xdotool key Return; sleep 5
at 640 500
shot 1
at 25 10; xdotool click 1; sleep 1  # File
at 40 89; xdotool click 1; sleep 1  # File > Save lesson...: the field is all selected
xdotool type --delay 30 "saved.json"; sleep 0.5; xdotool key Return
for i in $(seq 1 100); do [ -s saved.json ] && break; sleep 0.1; done
[ -s saved.json ] || fail "Save lesson wrote nothing"
at 25 10; xdotool click 1; sleep 1  # File
at 40 72; xdotool click 1; sleep 1  # File > Open lesson... one that is not there
xdotool type --delay 30 "missing.json"; sleep 0.5; xdotool key Return; sleep 2
)" + kSessionQuit;

TEST(CliViewXInput, ATeacherOpensAndSavesALessonThroughTheFileMenu) {
    if (!have_program("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
    if (!have_program("xdotool"))
        GTEST_SKIP() << "xdotool is not installed: real X input is not tested";
    TempDir dir;
    std::filesystem::copy_file(ACCELSCOPE_SOURCE_DIR "/docs/lessons/stack-vs-stackless.json",
                               dir / "lesson.json");
    std::string log;
    const RunResult r = run_session(dir, kLessonScript, log);
    ASSERT_NE(r.output.find("input session done"), std::string::npos) << r.output << "\napp:\n"
                                                                      << log;
    EXPECT_NE(r.output.find("explorer exit 0"), std::string::npos) << r.output << "\n" << log;
    // The lesson's scene (the default) and its stepper replaced the sphere, and the missing
    // lesson opened last was named and changed nothing: the explorer quit on the lesson.
    EXPECT_NE(log.find("error      Open lesson: missing.json: cannot be read"), std::string::npos)
        << log;
    EXPECT_NE(log.find("view       default (58284 triangles)"), std::string::npos) << log;
    EXPECT_NE(log.find("compare    stack vs stackless"), std::string::npos) << log;
    EXPECT_NE(log.find("stepper    stack, event 10 of 36"), std::string::npos) << log;
    const Png shot = load_png(dir / "accelscope-screenshot-1.png");
    EXPECT_EQ(shot.w, 1280);
    const nlohmann::json given = read_json(dir / "lesson.json"),
                         saved = read_json(dir / "saved.json");
    for (const char* key : {"scene", "structure", "stepper", "notes", "camera", "title"})
        EXPECT_EQ(saved[key], given[key]) << key;
}
