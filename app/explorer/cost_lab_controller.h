#pragma once
// The explorer's Cost lab (issue 17): measures the active structure (SAH and EPO with the lab's
// evaluation constants, and a ray batch of the view's camera traced and timed) whenever it
// changes or the panel asks, and runs the panel's sweeps, each on a background std::jthread; the
// UI thread asks, polls and takes the results (ui/cost_lab_state.h). GPU timings need the UI
// thread's GL context: a job asks for one and waits, and update() runs it on the UI thread.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/cost/sweep.h"
#include "core/render/camera.h"
#include "core/scene/scene.h"
#include "render/gpu_tracer.h"
#include "ui/commands.h"
#include "ui/cost_lab_state.h"
#include "ui/message_log.h"
#include "ui/structure_list.h"

namespace accelscope {

class CostLabController {
  public:
    explicit CostLabController(const Scene& scene) : scene_(scene) {}
    ~CostLabController();
    CostLabController(const CostLabController&) = delete;
    CostLabController& operator=(const CostLabController&) = delete;

    // Once a frame. `active`: the active structure (null: none); `next`: the Structure panel's
    // settings, the sweep's base; `camera`: the view's. `wait`: block until the work asked for
    // is done (headless runs).
    void update(CostLabState& state, const BuiltStructure* active, const AccelBuildParams& next,
                const Camera& camera, Commands& commands, MessageLog& log, bool wait = false);
    void stop();
    void report(const CostLabState& state) const;

  private:
    void start_measure(const CostLabState& state, const BuiltStructure& active,
                       const Camera& camera);
    void start_sweep(CostLabState& state, const BuiltStructure* active,
                     const AccelBuildParams& next, const Camera& camera);

    // A GPU timing a job waits for (ask_gpu, any thread) and the UI thread runs (serve_gpu).
    struct GpuAsk {
        const Accel* accel = nullptr;
        const RayBatch* batch = nullptr;
        Traversal traversal = Traversal::Stack;
        uint32_t repeat = 1;
        double seconds = 0.0;
        std::string error;
        bool taken = false, done = false;
    };
    std::string ask_gpu(const Accel& accel, const RayBatch& batch, Traversal t, uint32_t repeat,
                        double& seconds, const std::stop_token& stop);
    void serve_gpu();

    const Scene& scene_;
    uint32_t measured_serial_ = 0;  // the structure measured last (0: none)
    uint64_t measurements_ = 0;
    std::jthread measure_, sweep_;
    std::mutex mutex_;
    std::optional<CostLabEntry> entry_;               // a finished measurement, guarded by mutex_
    std::string measure_error_;                       // guarded by mutex_
    SweepAcrossResult partial_;                       // the sweep so far, guarded by mutex_
    uint64_t sweep_version_ = 0, shown_version_ = 0;  // guarded by mutex_
    std::atomic<bool> measuring_{false}, sweeping_{false};
    std::atomic<double> measure_progress_{0.0}, sweep_progress_{0.0};
    std::mutex gpu_mutex_;
    std::condition_variable gpu_cv_;
    std::deque<GpuAsk*> gpu_asks_;    // guarded by gpu_mutex_
    std::unique_ptr<GpuTracer> gpu_;  // the UI thread's, made on the first ask
    std::string gpu_unavailable_;     // why it could not be made
};

}  // namespace accelscope
