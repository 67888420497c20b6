#pragma once
// The explorer's ray-traced view as a background job: core render() on a std::jthread whose
// stop_token is the render's JobControl, so the UI thread only asks, polls and takes the image.
// A new request with other settings (camera, mode, size, tree) stops the running render first.
#include "core/bvh/bvh.h"
#include "core/render/render_settings.h"
#include "core/scene/scene.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace accelscope {

class RaytraceJob {
  public:
    RaytraceJob() = default;
    ~RaytraceJob() { cancel(); }
    RaytraceJob(const RaytraceJob&) = delete;
    RaytraceJob& operator=(const RaytraceJob&) = delete;

    // Renders `settings` of `scene` (which must outlive the job) over `bvh`, unless these are the
    // settings and tree of the render running or last finished. Returns whether it started one.
    bool request(const Scene& scene, std::shared_ptr<const Bvh> bvh, const RenderSettings& settings);
    // Stops the running render (waits for its current tiles) and forgets the last request.
    void cancel();
    // Blocks until the running render has finished (headless screenshots and tests).
    void wait();

    // The finished image not yet taken; each render's result is handed out once.
    std::optional<RenderResult> take();
    bool running() const { return running_.load(); }
    double progress() const { return progress_.load(); }

  private:
    std::jthread worker_;
    std::mutex mutex_;
    std::optional<RenderResult> done_;  // guarded by mutex_
    std::atomic<bool> running_{false};
    std::atomic<double> progress_{0.0};
    std::optional<RenderSettings> last_;  // what the running / last render was asked
    const Bvh* last_bvh_ = nullptr;
};

}  // namespace accelscope
