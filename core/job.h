#pragma once
// Long work is a job (ARCHITECTURE.md): it reports progress and honours a stop request.
// The GUI runs jobs on a worker thread; the CLI draws a progress bar from the same callback.
#include <functional>
#include <stop_token>

namespace accelscope {

struct JobControl {
    std::function<void(double fraction)> progress;  // 0..1, may be empty; called from any thread
    std::stop_token stop;                           // default: never stops

    void report(double fraction) const {
        if (progress) progress(fraction);
    }
    bool stopped() const { return stop.stop_requested(); }
};

}  // namespace accelscope
