#pragma once
// The View and Boxes panels' slice: what the 3D view draws (mesh, boxes, the ray-traced image)
// and how the camera moves; and what the app reports back about it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/accel/structure_kind.h"
#include "core/render/render_modes.h"
#include "core/simd/isa.h"
#include "render/box_overlay.h"
#include "render/scene_view.h"

namespace accelscope {

struct ViewState {
    ViewSettings view;
    BoxSelection boxes;
    bool fly_camera = false;  // WASD/QE + right-drag look instead of orbit/pan
    bool raytrace = false;    // the view shows the CPU renderer's image in raytrace_mode
    RenderMode raytrace_mode = RenderMode::Shaded;
    // The ray tracer: a traversal of the active structure's kind by name (empty: its default;
    // the wide BVHs' "scalar" or "simd") or one of ViewStatus::external_tracers ("embree"), and
    // the ISA of the SIMD kernels (none: auto).
    std::string raytrace_traversal;
    std::optional<Isa> raytrace_isa;
    // GPU tracers: show the difference view (the GPU's hits against the CPU's, per pixel).
    bool raytrace_difference = false;
    // A request (the View panel's button, `view --time-tracers`): trace this view with every
    // tracer of the kind in turn, then return to the chosen one.
    bool time_tracers = false;
};

// One tracer's last full-resolution pass of the current view.
struct TracerSpeed {
    std::string tracer;  // as the tracer combo names it ("simd", "gpu-stack", "embree8")
    std::string kernel;  // what ran ("avx512", "gpu llvmpipe ...")
    double mrays = 0.0;
};

struct ViewStatus {
    uint32_t tree_depth = 0;   // deepest node of the active structure (the depth slider's range)
    uint64_t boxes_drawn = 0;  // instances in the overlay after the last selection
    BoxValueRange box_range;   // the overlay's SAH-cost / primitive-count range (legend)
    bool raytrace_running = false;
    double raytrace_progress = 0.0;
    uint32_t raytrace_scale = 0;       // heatmaps: the count at the top of the colour bar
    uint32_t raytrace_pass_scale = 1;  // the shown image is at 1/scale resolution (progressive)
    double frame_ms = 0.0;             // the previous frame's wall time
    StructureKind raytrace_kind = StructureKind::Bvh;  // the traced structure's kind
    std::string raytrace_kernel;  // "avx512": the code the last pass ran (traversal_kernel)
    double raytrace_mrays = 0.0;  // the last pass's primary rays per second, in millions
    // Tracers besides the kind's traversals that the app offers (Embree's, when built with it),
    // and a line on why the chosen one is not the one tracing ("" when it is).
    std::vector<std::string> external_tracers;
    std::string raytrace_note;
    std::string raytrace_info;         // a line about the tracer ("structure uploaded in 0.01 s")
    bool raytrace_gpu = false;         // a GPU tracer traces the view (the difference view applies)
    double gpu_upload_seconds = -1.0;  // its upload of the active structure (< 0: none)
    std::string raytrace_difference;   // the difference view's counts ("" when not shown)
    // Every tracer's Mrays/s on this view (camera, mode, size and structure; another starts the
    // table over), in the order they were used; and the tracers still to time (time_tracers).
    std::vector<TracerSpeed> tracer_speeds;
    size_t tracers_to_time = 0;
    // The Boxes panel's histogram of the colouring value over the depth range (bin 0: zeros,
    // then log-spaced over box_histogram_range), and whether the Cost lab's measures are there.
    std::vector<float> box_histogram;
    BoxValueRange box_histogram_range;
    bool epo_measured = false, visits_measured = false;
    bool phase_known = false;  // the active structure was built by gpu-sah (BuildPhase colours)
};

}  // namespace accelscope
