#pragma once
// Acts on the Structure panel's requests between UI and drawing: starts builds (any structure
// kind) on the BuildJob
// (Build button; auto-rebuild a short while after the last parameter change, cancelling a running
// build), cancels, moves finished builds into the structure list, logs what happened, and keeps
// the state's view of the active structure (stats, has_bvh, ...) in step with the list.
#include <chrono>

#include "core/scene/scene.h"
#include "ui/build_job.h"
#include "ui/explorer_state.h"

namespace accelscope {

class BuildController {
  public:
    using Clock = std::chrono::steady_clock;
    // Auto-rebuild waits this long after the last parameter change (dragging a value changes it
    // every frame).
    static constexpr std::chrono::milliseconds kAutoRebuildDelay{250};

    explicit BuildController(const Scene& scene) : scene_(scene) {}

    // Builds on the calling thread and adds the result (start-up builds, `view --build`).
    void build_now(ExplorerState& state, const AccelBuildParams& params);
    void build_now(ExplorerState& state, const BvhBuildParams& params) {
        build_now(state, AccelBuildParams{StructureKind::Bvh, params, {}, {}});
    }

    // Once a frame, after the panels. Returns true when the active structure changed (built,
    // replaced, switched or deleted): the caller then re-uploads the box overlay.
    bool update(ExplorerState& state, Clock::time_point now = Clock::now());

    BuildJob& job() { return job_; }

  private:
    void start(ExplorerState& state, const AccelBuildParams& params, bool replace_active);
    void take_outcome(ExplorerState& state);
    bool sync_active(ExplorerState& state);

    const Scene& scene_;
    BuildJob job_;
    bool replace_active_ = false;   // the running build replaces the structure active at its start
    uint32_t replace_serial_ = 0;   // that structure (0: none, the result is added)
    bool params_seen_ = false;      // last_params_ holds a value
    AccelBuildParams last_params_;  // the parameters the last update saw
    bool change_pending_ = false;   // auto-rebuild: a change waits for the delay
    Clock::time_point changed_at_;
    uint32_t synced_serial_ = 0;  // the active structure the state shows (0: none)
};

}  // namespace accelscope
