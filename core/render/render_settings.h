#pragma once
// What a CPU render is asked to do and what it reports. Plain structs: the GUI edits them, the CLI
// parses them, JSON reports echo them.
#include <cstdint>
#include <string>
#include <vector>

#include "core/accel/traversals.h"
#include "core/render/camera.h"
#include "core/render/image.h"
#include "core/render/render_modes.h"

namespace accelscope {

struct RenderSettings {
    RenderMode mode = RenderMode::Shaded;
    uint32_t width = 1280, height = 800;
    Camera camera;       // `render` and `bench` use Camera::benchmark(scene.bounds)
    uint32_t tile = 16;  // tile edge in pixels: the unit of scheduling, progress and stopping
    // Heatmap modes: the count at the top of the colour map; 0 = the image's own maximum. A fixed
    // value makes images of different structures or builders comparable colour for colour.
    uint32_t heatmap_max = 0;
    bool legend = true;  // heatmap modes: draw the colour bar and its scale into the image
    // Which traversal traces the rays (one of the structure's: core/accel/traversal.h); all give
    // the same hits, the heatmaps show their costs.
    Traversal traversal = Traversal::Stack;

    static constexpr uint32_t kMaxSize = 16384;  // per side
    static constexpr uint32_t kMaxTile = 1024;
};

struct RenderResult {
    Image image;
    // Heatmap modes: the per-pixel count shown (box or prim tests), row-major like the image, so
    // a viewer can print the exact number under the cursor. Empty in the other modes.
    std::vector<uint32_t> counts;
    uint64_t rays = 0;  // primary rays traced (fewer than width * height when stopped)
    uint64_t hits = 0;  // of those, rays that hit a triangle
    // Totals over all rays; counted only in heatmap modes (the other modes trace with the null
    // observer, whose hooks compile away) and 0 there.
    uint64_t box_tests = 0, prim_tests = 0;
    uint32_t max_count = 0;      // heatmap modes: largest per-pixel count in the image
    uint32_t heatmap_scale = 0;  // heatmap modes: count mapped to the top of the colour map
    float depth_near = 0.0f, depth_far = 0.0f;  // depth mode: hit distances mapped to light/dark
    double seconds = 0.0;                       // wall time of tracing and shading
    bool complete = false;  // false when the job was stopped before every tile was traced

    double mrays_per_second() const { return seconds > 0.0 ? double(rays) / seconds * 1e-6 : 0.0; }
};

// Empty when valid; otherwise a message naming the parameter, its value and the valid range.
std::string validate(const RenderSettings& s);

// Whether a and b ask for the same image (so a finished or running render of one serves both).
bool same_image(const RenderSettings& a, const RenderSettings& b);

}  // namespace accelscope
