#include "app/cli/cli.h"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "render/gpu_bvh_builders.h"

namespace accelscope {

namespace {

// `accelscope` with no subcommand opens the explorer (`view`) on the bundled default scene, or,
// with no display to open a window on, renders that scene to this file in the current directory
// through the render subcommand itself (so there is one render path) and says why.
constexpr const char* kDefaultImage = "accelscope-default.png";

int parse_and_run(int argc, char** argv, bool& ran_subcommand) {
    CommandResult result;
    CLI::App app{"accelscope: explore ray-tracing acceleration structures"};
    app.require_subcommand(0, 1);
    add_info_command(app, result);
    add_build_command(app, result);
    add_render_command(app, result);
    add_bench_command(app, result);
    add_trace_command(app, result);
    add_view_command(app, result);
    add_calibrate_command(app, result);
    add_choose_command(app, result);
    add_sweep_command(app, result);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11 prints its message (or the help); every usage error exits with kExitUsage.
        const int rc = app.exit(e);
        ran_subcommand = true;
        return rc == 0 ? kExitOk : kExitUsage;
    }
    ran_subcommand = !app.get_subcommands().empty();
    // A stopped job ends its command early (it returns kExitInterrupted, or fails for want of a
    // result); either way the user learns that the signal stopped it, and where.
    if (interrupted() && ran_subcommand)
        return report_interrupted(app.get_subcommands().front()->get_name());
    return result.exit_code;
}

}  // namespace

int run_cli(int argc, char** argv) {
    // Before any thread starts (app/cli/interrupt.h): Ctrl-C stops the jobs through their token.
    install_interrupt_handler();
    register_gpu_bvh_builders();  // the gpu-* builder rows build through it
    try {
        bool ran = false;
        const int rc = parse_and_run(argc, argv, ran);
        if (ran) return rc;
        const char* display = std::getenv("DISPLAY");
        std::vector<std::string> args = {argc > 0 ? argv[0] : "accelscope", "view"};
        if (!display || !*display) {
            std::cout << "no subcommand and no display (DISPLAY is not set): rendering the bundled "
                         "default "
                         "scene to "
                      << kDefaultImage
                      << " instead of opening the explorer (see accelscope --help)\n";
            args = {argc > 0 ? argv[0] : "accelscope", "render", "--out", kDefaultImage};
        }
        std::vector<char*> render_argv;
        for (auto& a : args) render_argv.push_back(a.data());
        return parse_and_run(int(render_argv.size()), render_argv.data(), ran);
    } catch (const std::exception& e) {
        // Nothing in the hot path throws; this reports what does (out of memory, say) as a message.
        std::cerr << "accelscope: " << e.what() << "\n";
        return kExitFailure;
    }
}

}  // namespace accelscope
