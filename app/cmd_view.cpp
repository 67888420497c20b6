// `accelscope view [SCENE] [build options] [--build B1,B2,...] [--frames N --screenshot OUT.png]
//  [--depth-min A --depth-max B] [--leaves-only] [--wireframe] [--select-node N] [--raytrace MODE]
//  [--width W --height H] [--headless] [--no-settings]`:
// (with no SCENE, the last scene of the saved settings, when it still loads)
// the explorer window (or, with --headless, the same frames rendered offscreen through EGL).
#include "app/cli_common.h"
#include "app/commands.h"
#include "app/explorer.h"

#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace accelscope {

namespace {

struct ViewCommandOptions {
    std::string scene;
    BuildOptions build;
    std::vector<std::string> builds;  // --build: builder names, one structure each
    unsigned threads = 0;
    ExplorerOptions explorer;
    std::string raytrace;  // --raytrace MODE
};

constexpr uint32_t kMaxViewSize = 16384;

}  // namespace

void add_view_command(CLI::App& app, CommandResult& result) {
    auto opts = std::make_shared<ViewCommandOptions>();
    ExplorerOptions& e = opts->explorer;
    CLI::App* cmd = app.add_subcommand(
        "view", "open the explorer: the scene, its BVH node boxes and the structure panels");
    add_scene_argument(*cmd, opts->scene);
    add_build_options(*cmd, opts->build);
    add_threads_option(*cmd, opts->threads);
    cmd->add_option("--build", opts->builds,
                    "build one structure per builder named (comma-separated: " + builder_names() +
                        ") with the build options, side by side; the first is active")
        ->delimiter(',');
    cmd->add_option("--frames", e.frames,
                    "render this many frames, then exit (0 = until the window is closed; "
                    "--headless: " + std::to_string(ExplorerOptions::kHeadlessFrames) + ")")
        ->capture_default_str();
    cmd->add_option("--screenshot", e.screenshot, "write the final frame to this PNG (needs --frames or --headless)");
    cmd->add_option("--depth-min", e.boxes.depth_min, "shallowest node boxes drawn (root = 0)")
        ->capture_default_str();
    cmd->add_option("--depth-max", e.boxes.depth_max, "deepest node boxes drawn")->capture_default_str();
    cmd->add_flag("--leaves-only", e.boxes.leaves_only, "draw only the leaf boxes within the depth range");
    cmd->add_flag("--wireframe", e.view.wireframe, "draw the triangle edges over the shaded mesh");
    cmd->add_option("--select-node", e.select_node,
                    "select this node of the active structure (tree view, inspector, highlighted boxes)");
    cmd->add_option("--raytrace", opts->raytrace,
                    "show the CPU ray tracer's image in this mode (" + render_mode_names() + ")");
    cmd->add_option("--width", e.width, "window / image width in pixels")
        ->check(CLI::Range(1u, kMaxViewSize))
        ->capture_default_str();
    cmd->add_option("--height", e.height, "window / image height in pixels")
        ->check(CLI::Range(1u, kMaxViewSize))
        ->capture_default_str();
    cmd->add_flag("--no-settings", e.no_settings,
                  "neither read nor write the settings in the config folder ($XDG_CONFIG_HOME/accelscope)");
    cmd->add_flag("--headless", e.headless,
                  "no window: render into an offscreen framebuffer with EGL (no display needed)");

    cmd->callback([opts, &result] {
        if (const int rc = resolve_build_options(opts->build)) {
            result.exit_code = rc;
            return;
        }
        ExplorerOptions& e = opts->explorer;
        if (e.boxes.depth_min > e.boxes.depth_max) {
            std::cerr << "depth-min = " << e.boxes.depth_min << " is greater than depth-max = "
                      << e.boxes.depth_max << "\n";
            result.exit_code = kExitUsage;
            return;
        }
        if (!e.screenshot.empty() && !e.headless && e.frames == 0) {
            std::cerr << "--screenshot needs --frames N (or --headless): it saves the final frame\n";
            result.exit_code = kExitUsage;
            return;
        }
        if (!e.headless) {
            const char* display = std::getenv("DISPLAY");
            if (!display || !*display) {
                std::cerr << "accelscope view: no display (DISPLAY is not set). The explorer window "
                             "needs an X server: run it on a desktop or under xvfb-run, or pass "
                             "--headless to render offscreen with EGL.\n";
                result.exit_code = kExitFailure;
                return;
            }
        }
        if (!opts->raytrace.empty()) {
            e.raytrace = parse_render_mode(opts->raytrace);
            if (!e.raytrace) {
                std::cerr << "--raytrace: unknown mode '" << opts->raytrace << "' (valid: " << render_mode_names()
                          << ")\n";
                result.exit_code = kExitUsage;
                return;
            }
        }
        const ThreadLimit limit(opts->threads);
        e.scene = opts->scene;
        e.params = opts->build.params;
        for (const std::string& name : opts->builds) {
            const std::optional<BvhBuilder> b = parse_builder(name);
            if (!b) {
                std::cerr << "--build: unknown builder '" << name << "' (valid: " << builder_names() << ")\n";
                result.exit_code = kExitUsage;
                return;
            }
            BvhBuildParams p = e.params;
            p.builder = *b;
            e.builds.push_back(p);
        }
        result.exit_code = run_explorer(e);
    });
}

}  // namespace accelscope
