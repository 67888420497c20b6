#pragma once
// Running the explorer in a real X window under xvfb-run from the tests.
#include <cstdlib>
#include <string>

namespace accelscope::test {

// `xvfb-run -a -s 'SERVER_ARGS'` with a sanitizer preload (scripts/test-sanitizers.sh sets
// LD_PRELOAD for the project's binaries) taken off: the X server and xvfb-run's helpers (xauth,
// mcookie) are not built with ASan, and LeakSanitizer fails them on their own leaks. What runs
// inside gets the preload back through with_preload().
inline std::string xvfb_run(const std::string& server_args) {
    return "env -u LD_PRELOAD xvfb-run -a -s '" + server_args + "'";
}
inline std::string preload_value() {
    const char* p = std::getenv("LD_PRELOAD");
    return p ? p : "";
}
// "env LD_PRELOAD='...' " when this process runs under one, else "".
inline std::string with_preload() {
    if (preload_value().empty()) return {};
    std::string s = "env LD_PRELOAD='";
    return s.append(preload_value()).append("' ");
}

}  // namespace accelscope::test
