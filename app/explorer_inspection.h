#pragma once
// The explorer's inspection of the active structure of any kind, between the panels and the 3D
// view: follows the active structure (a shared copy of it and its lookups in the state, once per
// structure: state.tree for a BVH, state.accel for every kind), shows the selected node's subtree
// in the box overlay, selects what a click hits (a BVH's leaf holding the triangle, the kd leaf or
// grid cell containing the hit point), and runs the ray-traced view over the active structure (a
// background RaytraceJob whose image is drawn in place of the raster one).
#include <cstdint>
#include <string>

#include "core/render/raytrace_job.h"
#include "core/scene/scene.h"
#include "render/image_quad.h"
#include "render/scene_view.h"
#include "ui/explorer_state.h"

namespace accelscope {

class ExplorerInspection {
  public:
    // `initial_node` is selected in the first structure seen (kInvalidId: none).
    ExplorerInspection(const Scene& scene, uint32_t initial_node)
        : scene_(scene), initial_node_(initial_node) {}

    std::string init();  // GL objects: needs a current context

    // Once a frame, after the panels and the builds. `wait_for_image`: block until the ray-traced
    // image of this frame's camera is done (headless screenshots).
    void update(ExplorerState& state, SceneView& view, uint32_t width, uint32_t height,
                bool wait_for_image);
    // A left click (press and release without dragging) on the 3D view, not over a panel, selects
    // the leaf (grid: cell) the triangle under it picks; a click on the background clears it.
    void handle_click(ExplorerState& state, const SceneView& view, uint32_t width,
                      uint32_t height) const;
    // Selects the leaf / cell under pixel (x, y), y = 0 at the top; returns it (kInvalidId: none).
    uint32_t pick(ExplorerState& state, const SceneView& view, uint32_t x, uint32_t y,
                  uint32_t width, uint32_t height) const;
    // The frame's 3D view: the ray-traced image with the boxes over it, or the raster view.
    void draw(const ExplorerState& state, const SceneView& view, uint32_t width,
              uint32_t height) const;

    // The summary lines of a run: the selected node and the ray-traced view.
    void report(const ExplorerState& state) const;

  private:
    void follow_active(ExplorerState& state);

    const Scene& scene_;
    uint32_t initial_node_;
    uint32_t serial_ = 0;  // the active structure the state's tree copies (0: none)
    RaytraceJob job_;
    ImageQuad image_;
    bool have_image_ = false;
};

}  // namespace accelscope
