#pragma once
// What the explorer's panels read and edit. Panels never run algorithms (ARCHITECTURE.md): they
// edit parameters and raise requests; the app acts on them between UI and drawing, so one build
// function serves the panel, the CLI and the tests alike.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/accel/accel.h"
#include "core/accel/accel_build.h"
#include "core/bvh/build/build_params.h"
#include "core/bvh/stats/bvh_stats.h"
#include "core/bvh/stats/node_queries.h"
#include "core/kdtree/kd_queries.h"
#include "core/render/render_modes.h"
#include "render/box_overlay.h"
#include "render/scene_view.h"
#include "ui/hybrid_state.h"
#include "ui/message_log.h"
#include "ui/replay_state.h"
#include "ui/stepper_state.h"
#include "ui/structure_list.h"

namespace accelscope {

// Panels the View menu shows and hides (names in ui/panels.h panel_names()); the stepper, the
// optimisation replay, the hybrid decision and the file browser are the last four and start closed.
inline constexpr size_t kPanelCount = 12;
inline constexpr size_t kStructuresPanel = 4;
inline constexpr size_t kStepperPanel = kPanelCount - 4;
inline constexpr size_t kReplayPanel = kPanelCount - 3;
inline constexpr size_t kHybridPanel = kPanelCount - 2;
inline constexpr size_t kFileBrowserPanel = kPanelCount - 1;
constexpr std::array<bool, kPanelCount> make_panels_open() {
    std::array<bool, kPanelCount> a{};
    for (bool& b : a) b = true;
    a[kStepperPanel] = false;
    a[kReplayPanel] = false;
    a[kHybridPanel] = false;
    a[kFileBrowserPanel] = false;
    return a;
}

struct ExplorerState {
    // Scene (read only for the panels).
    std::string scene_name;
    uint64_t scene_triangles = 0;

    // Structure: the kind and parameters of the next build (params: a BVH's; kd_params,
    // grid_params: ALGORITHMS.md sections 3 and 2), and what the last build gave.
    StructureKind kind = StructureKind::Bvh;
    BvhBuildParams params;
    KdBuildParams kd_params;
    GridBuildParams grid_params;
    bool build_requested = false;  // set by the Build button; the app clears it when it rebuilds
    bool has_bvh = false;          // the active structure is a BVH
    BvhBuildParams built_params;   // what the active BVH was built with
    BvhStats stats;                // of the active BVH
    double build_seconds = 0.0;

    // Built structures side by side, one active (the fields above mirror the active one); the
    // background build (BuildController) and the requests the panels raise for it.
    StructureList structures;
    bool auto_rebuild = false;      // a parameter change rebuilds (debounced) into the active one
    bool cancel_requested = false;  // Cancel button; the app clears it
    bool build_running = false;     // set by the app each frame
    float build_progress = 0.0f;    // 0..1 of the running build
    bool rebuild_pending = false;   // auto-rebuild waits for the parameters to settle

    // Messages: load errors, builds finished or cancelled.
    MessageLog log;

    // Boxes and view.
    BoxSelection boxes;
    ViewSettings view;
    bool reset_camera_requested = false;
    bool frame_all_requested = false;        // View panel: fit the scene bounds
    bool frame_selection_requested = false;  // View panel: fit the selected node's box
    bool fly_camera = false;                 // WASD/QE + right-drag look instead of orbit/pan
    uint32_t tree_depth = 0;                 // deepest node of the current tree (slider range)
    uint64_t boxes_drawn = 0;                // instances in the overlay after the last selection
    BoxValueRange box_range;  // the overlay's SAH-cost / primitive-count range (legend)

    // Inspection of the active structure: a shared copy of it and its lookups (set by the app
    // whenever the active structure changes; the ray-traced view's job holds it while rendering),
    // the selected node (tree view, inspector links, picking; a grid: the cell index) and the tree
    // view's open nodes. `tree` is the active structure's BVH, null when it is not a BVH (the
    // stepper and the BHH13 replay read it); `accel` is the active structure of any kind.
    std::shared_ptr<const Bvh> tree;
    std::shared_ptr<const BvhIndex> tree_index;
    Accel accel;                              // empty kind-less default: Bvh with no tree
    std::shared_ptr<const KdIndex> kd_index;  // accel is a kd-tree
    std::shared_ptr<const std::vector<uint32_t>>
        grid_cells;  // accel is a grid: its non-empty cells, increasing
    uint32_t selected_node = kInvalidId;
    bool reveal_selected = false;  // tree view: open the selected node's ancestors and scroll to it
    std::unordered_set<uint32_t> tree_open;

    // Ray-traced view: the viewport shows the CPU renderer's image in raytrace_mode.
    bool raytrace = false;
    RenderMode raytrace_mode = RenderMode::Shaded;
    bool raytrace_running = false;   // set by the app each frame
    double raytrace_progress = 0.0;  // 0..1 of the running render
    uint32_t raytrace_scale =
        0;  // heatmap modes: the count at the top of the shown image's colour bar
    uint32_t raytrace_pass_scale =
        1;  // the shown image is at 1/scale of the view's resolution (progressive)

    // Traversal stepper (panel "Stepper").
    StepperState stepper;

    // Optimisation replay of BHH13 on the active structure (panel "Replay").
    ReplayState replay;

    // HKH11 grid-or-hierarchy decision for the scene (panel "Hybrid").
    HybridPanelState hybrid;

    // Frame timing, measured by the app: the previous frame's wall time.
    double frame_ms = 0.0;

    // Scenes and the menu bar: the shown scene's spec, the recent specs (newest first), the
    // panels shown (View menu; index as panel_names() in ui/panels.h) and the requests the menu,
    // the file browser and drag-and-drop raise for the app.
    std::string scene_spec;                     // as load_scene takes it ("" = the bundled default)
    std::vector<std::string> scene_extensions;  // supported file extensions (file browser filter)
    std::vector<std::string> procedural_specs;  // "procedural:NAME" entries the browser lists
    std::vector<std::string> recent;
    std::array<bool, kPanelCount> panel_open = make_panels_open();
    std::string open_requested;  // a SCENE spec to load ("" = none)
    bool loading = false;        // set by the app while a scene loads
    std::string loading_spec;
    bool screenshot_requested = false;  // File > Screenshot (as F12)
    bool quit_requested = false;        // File > Quit
};

// The parameters of the next build (Structure panel).
inline AccelBuildParams next_build_params(const ExplorerState& s) {
    return AccelBuildParams{s.kind, s.params, s.kd_params, s.grid_params};
}

// The stepper's overlay is shown: its panel is open and it has a traced ray.
inline bool stepper_shown(const ExplorerState& s) {
    return s.panel_open[kStepperPanel] && s.stepper.has_trace();
}

// The optimisation replay's overlay is shown: its panel is open and it has a recording.
inline bool replay_shown(const ExplorerState& s) {
    return s.panel_open[kReplayPanel] && s.replay.has_recording();
}

}  // namespace accelscope
