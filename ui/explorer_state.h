#pragma once
// What the explorer's panels read and edit. Panels never run algorithms (ARCHITECTURE.md): they
// edit parameters and raise requests; the app acts on them between UI and drawing, so one build
// function serves the panel, the CLI and the tests alike.
#include "core/bvh/build_params.h"
#include "core/bvh/bvh_stats.h"
#include "render/box_overlay.h"
#include "render/scene_view.h"

#include <cstdint>
#include <string>

namespace accelscope {

struct ExplorerState {
    // Scene (read only for the panels).
    std::string scene_name;
    uint64_t scene_triangles = 0;

    // Structure: the parameters of the next build, and what the last build gave.
    BvhBuildParams params;
    bool build_requested = false;  // set by the Build button; the app clears it when it rebuilds
    bool has_bvh = false;
    BvhBuildParams built_params;  // what the current tree was built with
    BvhStats stats;
    double build_seconds = 0.0;

    // Boxes and view.
    BoxSelection boxes;
    ViewSettings view;
    bool reset_camera_requested = false;
    uint32_t tree_depth = 0;   // deepest node of the current tree (slider range)
    uint64_t boxes_drawn = 0;  // instances in the overlay after the last selection

    // Frame timing, measured by the app: the previous frame's wall time.
    double frame_ms = 0.0;
};

}  // namespace accelscope
