#pragma once
// The explorer's ray-traced view as a background job: core render() on a std::jthread whose
// stop_token is the render's JobControl, so the UI thread only asks, polls and takes the image;
// progressive, so that a moved camera shows a coarse image within milliseconds.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/accel/accel.h"
#include "core/bvh/bvh.h"
#include "core/render/render_settings.h"
#include "core/render/renderer.h"
#include "core/scene/scene.h"

namespace accelscope {

// One finished pass: the image at 1/scale of the requested size (scale 1: the full image).
struct RaytracePass {
    RenderResult result;
    uint32_t scale = 1;
    bool final() const { return scale == 1; }
};

class RaytraceJob {
  public:
    RaytraceJob() = default;
    ~RaytraceJob() { cancel(); }
    RaytraceJob(const RaytraceJob&) = delete;
    RaytraceJob& operator=(const RaytraceJob&) = delete;

    // Renders `settings` of `scene` (which must outlive the job) over `bvh`, unless these are the
    // settings and tree of the render running or last finished. Returns whether it started one. A
    // request with other settings (camera, mode, size, tree) stops the running render first.
    bool request(const Scene& scene, std::shared_ptr<const Bvh> bvh,
                 const RenderSettings& settings) {
        return request(scene, Accel::of(std::move(bvh)), settings);
    }
    // The same over a structure of any kind (shared: the job holds it while rendering), or, with
    // `tracer`, traced by it instead (renderer.h: picture modes only; the structure is unused).
    bool request(const Scene& scene, Accel accel, const RenderSettings& settings,
                 std::shared_ptr<const ExternalTracer> tracer = nullptr);
    // Stops the running render (waits for its current tiles) and forgets the last request.
    void cancel();
    // Blocks until the running render has finished (headless screenshots and tests).
    void wait();

    // The newest finished pass not yet taken (an older one not taken is dropped); each is handed
    // out once.
    std::optional<RaytracePass> take();
    // Passes at 1/8 and 1/2 resolution before the full one (on by default; 1/64 + 1/4 + 1 of the
    // rays, 27% more work in all), each handed out as soon as it is done, so a moved camera shows
    // a coarse image instead of a stale one until the full image is ready (the viewport draws any
    // pass stretched over it); off: the full image only.
    void set_progressive(bool on) { progressive_ = on; }
    // Called on the worker thread with every finished pass, before it can be taken (tests, logs).
    void set_pass_callback(std::function<void(const RaytracePass&)> fn) {
        on_pass_ = std::move(fn);
    }
    // Passes the running / last request has finished.
    uint32_t passes_done() const { return passes_done_.load(); }

    // The resolution divisors of a progressive request, coarse to full (a pass smaller than one
    // pixel across is skipped).
    static constexpr uint32_t kPassScales[] = {8, 2, 1};
    bool running() const { return running_.load(); }
    double progress() const { return progress_.load(); }

  private:
    std::jthread worker_;
    std::mutex mutex_;
    std::optional<RaytracePass> done_;  // guarded by mutex_
    bool progressive_ = true;
    std::function<void(const RaytracePass&)> on_pass_;
    std::atomic<uint32_t> passes_done_{0};
    std::atomic<bool> running_{false};
    std::atomic<double> progress_{0.0};
    std::optional<RenderSettings> last_;    // what the running / last render was asked
    const void* last_structure_ = nullptr;  // the running / last request's structure or tracer
};

}  // namespace accelscope
