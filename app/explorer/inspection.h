#pragma once
// The explorer's inspection of the active structure of any kind, between the panels and the 3D
// view: the selected node's subtree in the overlay, click picking (the node table's pick), and the
// ray-traced view (a background RaytraceJob whose image replaces the raster one).
#include <cstdint>
#include <string>
#include <vector>

#include "app/explorer/embree_tracers.h"
#include "app/explorer/explorer_state.h"
#include "app/explorer/gpu_view.h"
#include "core/render/raytrace_job.h"
#include "core/scene/scene.h"
#include "render/image_quad.h"
#include "render/scene_view.h"

namespace accelscope {

class Inspection {
  public:
    // `initial_node` is selected in the first structure seen (kInvalidId: none).
    Inspection(const Scene& scene, uint32_t initial_node)
        : scene_(scene), initial_node_(initial_node), embree_(scene), gpu_(scene) {}
    std::string init();  // GL objects: needs a current context

    // Once a frame, after the panels and the builds; width x height: the 3D view's size.
    // `wait_for_image`: block until the ray-traced image of this frame's camera is done.
    void update(ExplorerState& state, SceneView& view, uint32_t width, uint32_t height,
                bool wait_for_image);
    // Selects the node the triangle under view pixel (x, y) picks (y = 0 at the top); returns it
    // (kInvalidId: none); a click on the background clears the selection.
    uint32_t pick(ExplorerState& state, const SceneView& view, uint32_t x, uint32_t y,
                  uint32_t width, uint32_t height) const;
    // The frame's 3D view: the ray-traced image with the boxes over it, or the raster view.
    void draw(const ExplorerState& state, const SceneView& view, uint32_t width,
              uint32_t height) const;
    // Whether view pixel (x, y) is a mismatch of the GPU tracer's difference view.
    bool mismatch_at(const ExplorerState& state, uint32_t x, uint32_t y, uint32_t width,
                     uint32_t height) const;
    // The summary lines of a run: the selected node and the ray-traced view.
    void report(const ExplorerState& state) const;

  private:
    // The GPU tracers' frame: false when they cannot trace (the CPU then traces, and the note
    // says why).
    bool update_gpu(ExplorerState& state, RenderSettings settings, const GpuTraceRequest& request,
                    bool wait_for_image);
    void show(ExplorerState& state, RaytracePass pass, const std::string& kernel,
              const std::string& tracer);
    // The tracer speed table and the time-every-tracer sequence (ViewStatus::tracer_speeds).
    void follow_speeds(ExplorerState& state, const RenderSettings& settings);
    // Follows the active structure: its shared data and node table into state.active, its boxes
    // into the overlay.
    void follow_active(ExplorerState& state, SceneView& view);

    const Scene& scene_;
    uint32_t initial_node_;
    uint32_t serial_ = 0;   // the active structure state.active shows (0: none)
    EmbreeTracers embree_;  // the View panel's "embree" tracers, built when first chosen
    GpuView gpu_;           // the View panel's "gpu" tracers, on this thread's GL context
    std::string last_gpu_error_;
    RaytraceJob job_;
    std::string last_embree_error_;  // logged once, not every frame
    std::string kernel_;  // what traces the running / last request (the View panel's "kernel")
    ImageQuad image_;
    bool have_image_ = false;
    std::optional<Isa> isa_;            // the ISA last forced for the ray tracer (none: auto)
    std::string tracer_;                // the tracer's name for the speed table (with kernel_)
    RenderSettings speeds_view_;        // the view the speed table is of
    const void* speeds_of_ = nullptr;   // ... and the structure
    std::vector<std::string> to_time_;  // time_tracers: the tracers still to trace, current first
    std::string time_restore_;          // ... and the tracer chosen before
    uint32_t frames_timed_ = 0;         // frames since the current one was chosen
};

}  // namespace accelscope
