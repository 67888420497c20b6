#pragma once
// The explorer's traversal stepper, between the Stepper panel (ui/stepper_state.h) and the 3D
// view: picks a ray, records the chosen traversals of it (docs/algorithms.md section 9), replays
// them to the panel's position (core/stepper/trace_replay.h), auto-plays and draws the overlay.
#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/explorer/explorer_state.h"
#include "core/accel/accel.h"
#include "core/accel/node_table.h"
#include "core/scene/scene.h"
#include "render/box_batch.h"
#include "render/line_batch.h"
#include "render/scene_view.h"

namespace accelscope {

class StepperController {
  public:
    explicit StepperController(const Scene& scene) : scene_(scene) {}
    ~StepperController();
    StepperController(const StepperController&) = delete;
    StepperController& operator=(const StepperController&) = delete;
    std::string init();  // GL objects: needs a current context

    // A click on view pixel (x, y) while picking is armed: returns true when it was taken (the
    // inspection's picking then ignores it).
    bool handle_click(ExplorerState& state, const SceneView& view, uint32_t x, uint32_t y,
                      uint32_t width, uint32_t height);
    // Chooses the primary ray of the view's camera through pixel (x, y), y = 0 at the top.
    void pick_pixel(ExplorerState& state, const SceneView& view, uint32_t x, uint32_t y,
                    uint32_t width, uint32_t height);
    // Once a frame after the panels: commands, recording, auto-play (dt seconds), replay, overlay.
    // `wait`: block until a kd-tree / grid being built for the stepper is done (headless runs).
    void update(ExplorerState& state, double dt, bool wait = false);
    void draw(const ExplorerState& state, const SceneView& view, uint32_t width,
              uint32_t height) const;

    // A summary line of a run (headless runs print it).
    void report(const ExplorerState& state) const;

  private:
    // Records the chosen traversals of the ray (a click while picking is armed, a secondary ray
    // from the hit, or the typed ray) on their structures with EventRecorder.
    void record(ExplorerState& state);
    // The ray, its current [t_min, t_max] segment, the closest hit and the boxes of the current,
    // visited, culled and stacked nodes.
    // And the ray-plane diagram of the same boxes (ui/ray_diagram.h).
    void rebuild_overlay(ExplorerState& state);
    // The structure a traversal of kind k runs on: the active structure when it is of kind k,
    // else (kd-tree, grid) the stepper's own, built in the background the first time one is
    // chosen and kept for the scene, empty while it is not built yet; a BVH traversal needs the
    // active structure to be a BVH.
    struct Target {
        Accel accel;
        std::shared_ptr<const NodeTable> nodes;
    };
    Target structure(StructureKind k, const ExplorerState& state);
    const NodeTable* nodes_of(const TraceRecording& rec) const;
    void take_built();  // moves a finished background build in

    std::map<StructureKind, Target> own_;  // the stepper's own structures (default parameters)
    Target a_, b_;                         // what the recordings ran on
    std::jthread builder_;
    std::atomic<bool> building_{false};
    std::mutex built_mutex_;
    Accel built_;  // guarded by built_mutex_: the finished background build, not yet taken
    bool record_pending_ = false;  // a recording waits for a structure

    const Scene& scene_;
    uint32_t serial_ = 0;  // the structure the recordings were made on
    BoxBatch boxes_;
    LineBatch lines_;
    size_t shown_a_ = ~size_t(0), shown_b_ = ~size_t(0);  // replayed positions the overlay shows
    const void* shown_rec_ = nullptr;
    float shown_angle_ = 0.0f;  // the diagram's plane the overlay was made for
    glm::vec3 shown_up_{0.0f};
};

}  // namespace accelscope
