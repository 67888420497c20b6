#include "render/gpu_bvh_builders.h"

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>
#include <utility>

#include "core/bvh/build/build_log.h"
#include "core/bvh/build/build_params.h"
#include "core/bvh/build/gpu_bvh_backend.h"
#include "core/job.h"
#include "render/gl_context.h"
#include "render/gpu_lbvh.h"
#include "render/gpu_sah.h"

namespace accelscope {

namespace {

// The thread and its context. Never destroyed: the thread waits for work until the process
// ends (joining it from a static destructor could run after the GL driver's own exit handlers).
class GpuBuildThread {
  public:
    static GpuBuildThread& get() {
        static GpuBuildThread* t = new GpuBuildThread;
        return *t;
    }
    // Runs f on the thread and waits for it.
    template <class F>
    auto run(F&& f) -> decltype(f()) {
        std::packaged_task<decltype(f())()> task(std::forward<F>(f));
        auto result = task.get_future();
        {
            const std::lock_guard lock(mutex_);
            tasks_.emplace_back([&task] { task(); });
        }
        cv_.notify_one();
        return result.get();
    }
    const std::string& problem() const { return problem_; }
    uint64_t max_primitives() const { return max_primitives_; }
    GpuLbvh* lbvh() { return lbvh_.get(); }
    GpuSah* sah() { return sah_.get(); }

  private:
    GpuBuildThread() {
        std::promise<void> ready;
        thread_ = std::thread([this, &ready] {
            open();
            ready.set_value();
            loop();
        });
        ready.get_future().wait();
        thread_.detach();
    }
    void open() {
        std::string error;
        GlContextOptions options;
        options.debug = false;
        context_ = HeadlessContext::create(options, error);
        if (!context_) {
            problem_ = "no OpenGL context for the GPU builders: " + error;
            return;
        }
        lbvh_ = GpuLbvh::create(error);
        if (lbvh_) sah_ = GpuSah::create(error);
        if (!lbvh_ || !sah_) {
            problem_ = error;
            return;
        }
        max_primitives_ = GpuLbvh::max_primitives();
    }
    void loop() {
        for (;;) {
            std::function<void()> task;
            {
                std::unique_lock lock(mutex_);
                cv_.wait(lock, [&] { return !tasks_.empty(); });
                task = std::move(tasks_.front());
                tasks_.pop_front();
            }
            task();
        }
    }

    std::thread thread_;
    std::mutex mutex_;
    std::condition_variable cv_;
    std::deque<std::function<void()>> tasks_;
    std::unique_ptr<HeadlessContext> context_;
    std::unique_ptr<GpuLbvh> lbvh_;
    std::unique_ptr<GpuSah> sah_;
    std::string problem_;
    uint64_t max_primitives_ = 0;
};

thread_local std::shared_ptr<const GpuPoolLog> t_last_pool;  // of the asking thread

std::string problem() { return GpuBuildThread::get().problem(); }

uint64_t max_primitives() { return GpuBuildThread::get().max_primitives(); }

std::string build(BvhBuilder builder, const BuildPrims& prims, const BvhBuildParams& p,
                  const JobControl& job, Bvh& out, BvhBuildLog* log) {
    GpuBuildThread& t = GpuBuildThread::get();
    if (!t.problem().empty()) return t.problem();
    if (job.stopped()) return {};
    GpuBuildReport report;
    GpuPoolReport pool;
    std::string err;
    if (builder == BvhBuilder::GpuLbvh)
        err = t.run([&] { return t.lbvh()->build(prims, p.top_down(), out, &report); });
    else if (builder == BvhBuilder::GpuSah)
        err = t.run([&] { return t.sah()->build(prims, p.binned_sah(), out, &report, &pool); });
    else
        return "not a GPU builder";
    if (log) {
        log->gpu_seconds = report.gpu_seconds;
        log->gpu_upload_seconds = report.upload_seconds;
        log->gpu_download_seconds = report.download_seconds;
        log->gpu_dispatches = report.dispatches;
        log->gpu_timer_used = report.timer_used;
        log->gpu_pool_rounds = pool.rounds;
        log->gpu_pool_tasks = pool.tasks;
    }
    t_last_pool = builder == BvhBuilder::GpuSah && err.empty()
                      ? std::make_shared<const GpuPoolLog>(std::move(pool))
                      : nullptr;
    job.report(1.0);
    return err;
}

}  // namespace

std::shared_ptr<const GpuPoolLog> take_gpu_pool_log() {
    return std::exchange(t_last_pool, nullptr);
}

void register_gpu_bvh_builders() {
    GpuBvhBackend b;
    b.problem = problem;
    b.max_primitives = max_primitives;
    b.build = build;
    register_gpu_bvh_backend(b);
}

}  // namespace accelscope
