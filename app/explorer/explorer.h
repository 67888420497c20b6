#pragma once
// The explorer: loads a scene, builds its structures, and runs the frame loop of the 3D view and
// the docked panels, in a GLFW window or headless (EGL surfaceless into an offscreen framebuffer).
#include <cstdint>
#include <optional>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "app/explorer/step_export.h"
#include "core/accel/accel_build.h"
#include "core/accel/traversals.h"
#include "core/bvh/build/build_params.h"
#include "core/bvh/replay/insertion_replay.h"
#include "core/cost/sweep.h"
#include "core/render/camera.h"
#include "core/render/render_modes.h"
#include "render/box_overlay.h"
#include "render/scene_view.h"
#include "ui/lesson_notes.h"

namespace accelscope {

// The traversal stepper at start (`view --stepper-pixel` etc.): opens the Stepper panel and traces
// the primary ray through a pixel of the window (y = 0 at the top) that lies in the 3D view.
struct StepperStart {
    bool enabled = false;
    uint32_t x = 0, y = 0;
    Traversal traversal = Traversal::Stackless;
    std::optional<Traversal> compare;  // side by side with this one
    bool any_hit = false;
    size_t position = ~size_t(0);  // events (side by side: tests) applied; ~0 = the end
    float orbit_degrees =
        0.0f;  // then turn the camera about its target, to see the ray from the side
    // A lesson's ray, exactly (instead of the pixel's): traced as a typed ray, then labelled with
    // what it was made from (a pixel: the 3D view's pixel_x, pixel_y).
    std::optional<Ray> ray;
    std::string ray_source = "typed";
    uint32_t pixel_x = 0, pixel_y = 0;
    // `--stepper-diagram [--diagram-angle DEG] [--diagram-svg FILE]`: open the Ray diagram panel,
    // its plane turned so about the ray, and write its SVG at the end of the run.
    bool diagram = false;
    float diagram_angle = 0.0f;
    std::string diagram_svg;
};

// The replay at start (`view --replay [--replay-source incremental]`): opens the Replay panel and
// records the BHH13 optimisation of the active structure's tree with params.insertion, or a BHH15
// incremental build of the scene with params.incremental.
struct ReplayStart {
    bool enabled = false;
    RecordingKind source = RecordingKind::Optimisation;
    // `view --stream-preview [--stream-chunks N --stream-delay MS]`: start the streaming preview
    // (app/explorer/streaming_preview.h) instead of (or besides) a recording.
    bool stream = false;
    uint32_t stream_chunks = 32;
    float stream_delay_ms = 50.0f;
    uint32_t stream_stop_after = 0;  // > 0: stop once this many chunks are in
    size_t position = ~size_t(0);    // events applied; ~0 = the end
};

// The hybrid decision at start (`view --hybrid R [--hybrid-verify]`): opens the Hybrid panel and
// decides for R rays.
struct HybridStart {
    double rays = 0.0;  // 0: not asked
    bool verify = false;
};

// `view --cost-lab`: open the Cost lab (it measures the active structure), with this batch;
// `--cost-lab-sweep SPEC`: and run this sweep (one or two specs, as `sweep --param`) and export
// it.
struct CostLabStart {
    bool open = false;
    std::string rays = "primary";
    std::vector<SweepParam> sweep;
    std::vector<StructureKind> kinds;  // `--cost-lab-kinds`: the sweep across these
    bool gpu = false;                  // `--cost-lab-gpu`: time on the GPU tracer too
    bool rank_gpu = false;             // `--cost-lab-rank gpu`
    bool nodes = false;                // `--cost-lab-nodes`: open the node shares section
    std::string export_base;  // `--cost-lab-export BASE`: then write BASE.json and BASE.csv
};

struct ExplorerOptions {
    std::string scene;  // a SCENE spec as load_scene takes it
    BvhBuildParams params;
    // Structures built before the first frame, the first one active; empty: one of params.
    std::vector<BvhBuildParams> builds;
    // `view --structure kdtree|grid`: this kd-tree / grid is built first (and is active), and the
    // Structure panel starts with its kind and parameters.
    std::optional<AccelBuildParams> structure;
    BoxSelection boxes;
    ViewSettings view;
    uint32_t width = 1280, height = 800;
    // Frames to render before exiting; 0 = until the window is closed (headless: kHeadlessFrames).
    uint32_t frames = 0;
    std::string screenshot;              // PNG of the final frame, when set
    uint32_t select_node = kInvalidId;   // node selected in the first structure (tree, inspector)
    std::optional<RenderMode> raytrace;  // start in the ray-traced view, in this mode
    std::string tracer;  // `view --tracer`: the ray-traced view's tracer (empty: kind's default)
    bool difference = false;    // `view --difference`: a GPU tracer's difference view
    bool time_tracers = false;  // `view --time-tracers`: time every tracer on the view, in turn
    StepperStart stepper;
    HybridStart hybrid;
    CostLabStart cost_lab;
    // Measurement: at the second frame turn auto-rebuild on and change K_T as a user would in the
    // Structure panel; report the time until the rebuilt structure is on screen, then exit.
    bool measure_rebuild = false;
    ReplayStart replay;
    bool headless = false;
    // Settings (layout, recent scenes, last scene, open panels) are read from and written to
    // the user's config folder (app/explorer/settings.h) unless this is set.
    bool no_settings = false;
    bool hide_panels = false;      // `view --hide-panels`: start as after Tab, the window all view
    std::optional<Camera> camera;  // `view --camera`: the first scene's camera (else benchmark)
    // A lesson's (app/explorer/lesson.h): the panels it opens and closes, and its notes.
    std::vector<std::pair<std::string, bool>> panels;
    std::optional<float> left, right, bottom;  // the docked regions' sizes
    std::vector<LessonNote> notes;
    std::string lesson;  // `view --lesson FILE`: the file it came from (File > Save lesson)
    std::string lesson_title;
    bool size_given = false;  // --width / --height given: a lesson's window size does not apply
    std::string save_lesson;  // `view --save-lesson FILE`: write the set-up state there, exit
    bool predict = false;     // `view --predict`: predict mode on in the Stepper and Replay panels
    // `view --export OUT.gif|DIR --from N --to M --export-of view|diagram|both`: export the
    // stepper's (or the replay's) positions once set up, then exit (headless).
    StepExportRequest export_steps;
    // A stop request (Ctrl-C in the terminal: app/cli/interrupt.h) ends the frame loop as File >
    // Quit does: settings saved, background jobs stopped, no screenshot of an unfinished run.
    std::stop_token stop;

    // ImGui sizes an auto-fit window during its first frame and shows it from the second: a
    // headless run draws three frames by default so its final frame shows the panels laid out.
    static constexpr uint32_t kHeadlessFrames = 3;
    static constexpr uint32_t kMeasureRebuildFrames =
        10000;  // headless bound of --measure-*, --time-tracers
};

// Returns the process exit code (kExitOk, kExitFailure).
int run_explorer(const ExplorerOptions& options);

}  // namespace accelscope
