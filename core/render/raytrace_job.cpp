#include "core/render/raytrace_job.h"

#include <algorithm>
#include <vector>

#include "core/render/renderer.h"

namespace accelscope {

bool RaytraceJob::request(const Scene& scene, Accel accel, const RenderSettings& settings,
                          std::shared_ptr<const ExternalTracer> tracer) {
    const void* source = tracer ? static_cast<const void*>(tracer.get()) : accel.data();
    if (last_ && last_structure_ == source && same_image(*last_, settings)) return false;
    cancel();
    last_ = settings;
    last_structure_ = source;
    progress_ = 0.0;
    passes_done_ = 0;
    running_ = true;
    std::vector<uint32_t> scales;
    for (uint32_t scale : kPassScales)
        if (scale == 1 || (progressive_ && settings.width >= scale && settings.height >= scale))
            scales.push_back(scale);
    worker_ = std::jthread([this, &scene, accel = std::move(accel), tracer = std::move(tracer),
                            settings, scales](std::stop_token stop) {
        // Progress over all passes, weighted by their ray counts.
        double total = 0.0, before = 0.0;
        for (uint32_t s : scales) total += 1.0 / double(s * s);
        for (uint32_t scale : scales) {
            RenderSettings pass = settings;
            pass.width = std::max(1u, settings.width / scale);
            pass.height = std::max(1u, settings.height / scale);
            const double weight = 1.0 / double(scale * scale);
            JobControl job;
            job.stop = stop;
            job.progress = [this, before, weight, total](double f) {
                progress_ = (before + f * weight) / total;
            };
            RenderResult result =
                tracer ? render(scene, *tracer, pass, job) : render(scene, accel, pass, job);
            if (!result.complete) break;
            before += weight;
            RaytracePass finished{std::move(result), scale};
            if (on_pass_) on_pass_(finished);
            {
                const std::lock_guard lock(mutex_);
                done_ = std::move(finished);
            }
            ++passes_done_;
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
    last_structure_ = nullptr;
    const std::lock_guard lock(mutex_);
    done_.reset();
}

void RaytraceJob::wait() {
    if (worker_.joinable()) worker_.join();
}

std::optional<RaytracePass> RaytraceJob::take() {
    const std::lock_guard lock(mutex_);
    std::optional<RaytracePass> r = std::move(done_);
    done_.reset();
    return r;
}

}  // namespace accelscope
