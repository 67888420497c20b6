#include "app/cli.h"

#include <CLI/CLI.hpp>

namespace accelscope {

int run_cli(int argc, char** argv) {
    CLI::App app{"accelscope: explore ray-tracing acceleration structures"};
    app.require_subcommand(0, 1);
    CLI11_PARSE(app, argc, argv);
    return 0;
}

}  // namespace accelscope
