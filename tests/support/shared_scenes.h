#pragma once
// Access to ../shared/scenes for tests; tests that need a file skip with a message without it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace accelscope::test {

inline std::filesystem::path shared_scene(const std::string& relative) {
    return std::filesystem::path(ACCELSCOPE_SHARED_SCENES) / relative;
}

}  // namespace accelscope::test

// Skips the current test when the shared scene is not there (a fresh clone has no ../shared).
#define ACCELSCOPE_REQUIRE_SHARED_SCENE(path)                                      \
    do {                                                                           \
        if (!std::filesystem::exists(path))                                        \
            GTEST_SKIP() << "shared scene not found: " << (path).string()          \
                         << " (tests on ../shared/scenes are skipped without it)"; \
    } while (0)
