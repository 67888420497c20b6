#include "render/raytrace_job.h"

#include "core/render/renderer.h"

namespace accelscope {

namespace {

bool same_camera(const Camera& a, const Camera& b) {
    return a.eye == b.eye && a.target == b.target && a.up == b.up && a.vfov_degrees == b.vfov_degrees;
}

bool same_settings(const RenderSettings& a, const RenderSettings& b) {
    return a.mode == b.mode && a.width == b.width && a.height == b.height && same_camera(a.camera, b.camera) &&
           a.tile == b.tile && a.heatmap_max == b.heatmap_max && a.legend == b.legend &&
           a.traversal == b.traversal;
}

}  // namespace

bool RaytraceJob::request(const Scene& scene, std::shared_ptr<const Bvh> bvh, const RenderSettings& settings) {
    if (last_ && last_bvh_ == bvh.get() && same_settings(*last_, settings)) return false;
    cancel();
    last_ = settings;
    last_bvh_ = bvh.get();
    progress_ = 0.0;
    running_ = true;
    worker_ = std::jthread([this, &scene, bvh = std::move(bvh), settings](std::stop_token stop) {
        JobControl job;
        job.stop = stop;
        job.progress = [this](double f) { progress_ = f; };
        RenderResult result = render(scene, *bvh, settings, job);
        if (result.complete) {
            const std::lock_guard lock(mutex_);
            done_ = std::move(result);
        }
        running_ = false;
    });
    return true;
}

void RaytraceJob::cancel() {
    if (worker_.joinable()) {
        worker_.request_stop();
        worker_.join();
    }
    running_ = false;
    last_.reset();
    last_bvh_ = nullptr;
    const std::lock_guard lock(mutex_);
    done_.reset();
}

void RaytraceJob::wait() {
    if (worker_.joinable()) worker_.join();
}

std::optional<RenderResult> RaytraceJob::take() {
    const std::lock_guard lock(mutex_);
    std::optional<RenderResult> r = std::move(done_);
    done_.reset();
    return r;
}

}  // namespace accelscope
