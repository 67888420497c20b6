#pragma once
// Headless explorer screenshots in the app tests: load a PNG, count the pixels that differ in the
// part of the 3D view that no panel covers while the stepper or the replay panel is open (between
// the left column and the panel on the right, above the bottom row, at 1280 x 800), and tell a
// run that found no EGL surfaceless context (the tests then skip).
#include <gtest/gtest.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <stb_image.h>
#pragma GCC diagnostic pop

#include <filesystem>
#include <vector>

#include "cli_runner.h"

namespace accelscope::test {

struct Png {
    int w = 0, h = 0;
    std::vector<unsigned char> rgba;
};

inline Png load_png(const std::filesystem::path& p) {
    Png out;
    int channels = 0;
    unsigned char* data = stbi_load(p.string().c_str(), &out.w, &out.h, &channels, 4);
    if (!data) return out;
    out.rgba.assign(data, data + size_t(out.w) * size_t(out.h) * 4);
    stbi_image_free(data);
    return out;
}

// Pixels that differ between a and b in [x0, x1) x [y0, y1).
inline size_t region_difference(const Png& a, const Png& b, int x0, int y0, int x1, int y1) {
    size_t n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const size_t i = (size_t(y) * size_t(a.w) + size_t(x)) * 4;
            n += a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] ||
                 a.rgba[i + 2] != b.rgba[i + 2];
        }
    return n;
}

inline size_t view_difference(const Png& a, const Png& b) {
    return region_difference(a, b, 350, 40, 780, 590);
}

inline bool no_egl(const RunResult& r) {
    return r.exit_code == 1 && r.output.find("EGL") != std::string::npos;
}

}  // namespace accelscope::test
