#pragma once
// The explorer's optimisation replay, between the Replay panel (ui/replay_state.h) and the 3D view:
// records the BHH13 optimisation of a copy of the active structure's tree (Record button,
// `view --replay`), replays the events up to the panel's position (core/bvh/insertion_replay.h),
// advances auto-play, adds the optimised tree as a structure on request, and draws the boxes of
// the removed node, the candidates of the current search (by induced cost), the subtree being
// inserted, the chosen sibling and the new parent over the frame.
#include <cstdint>
#include <memory>
#include <string>

#include "core/bvh/build_params.h"
#include "core/bvh/build_prims.h"
#include "core/bvh/insertion_replay.h"
#include "core/scene/scene.h"
#include "render/box_batch.h"
#include "render/scene_view.h"
#include "ui/explorer_state.h"

namespace accelscope {

class ExplorerReplay {
  public:
    explicit ExplorerReplay(const Scene& scene) : scene_(scene) {}
    std::string init();  // GL objects: needs a current context

    // Optimises a copy of the active tree with state.params.insertion, recording (synchronous:
    // Sponza's whole optimisation takes about a tenth of a second).
    void record(ExplorerState& state);
    // Once a frame after the panels: requests, auto-play (dt seconds), replay, overlay.
    void update(ExplorerState& state, double dt);
    void draw(const ExplorerState& state, const SceneView& view, uint32_t width,
              uint32_t height) const;

    // A summary line of a run (headless runs print it).
    void report(const ExplorerState& state) const;

  private:
    void add_structure(ExplorerState& state);
    void rebuild_overlay(const ExplorerState& state);

    const Scene& scene_;
    std::unique_ptr<BuildPrims> prims_;              // of scene_, made at the first recording
    BvhBuildParams recorded_params_;                 // the parameters of the structure recorded on
    std::shared_ptr<const InsertionRecording> rec_;  // what replayer_ replays (kept alive here)
    std::unique_ptr<InsertionReplayer> replayer_;
    BoxBatch boxes_;
    size_t shown_ = ~size_t(0);  // the replayed position the overlay shows
};

}  // namespace accelscope
