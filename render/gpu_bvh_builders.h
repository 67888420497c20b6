#pragma once
// The GPU BVH builders' backend (core/bvh/build/gpu_bvh_backend.h; issue 18): builds run on one
// thread of their own that holds its own EGL surfaceless context, made on the first use, so any
// thread may build (the explorer's build jobs, the CLI) and no caller's current context (the
// explorer's window) is touched. The program calls register_gpu_bvh_builders() at start.
#include <memory>

#include "core/bvh/build/gpu_pool_log.h"

namespace accelscope {

void register_gpu_bvh_builders();

// The task pool's log of the last gpu-sah build this thread asked for (null: none since the last
// take). The explorer's build jobs keep it with the structure they built.
std::shared_ptr<const GpuPoolLog> take_gpu_pool_log();

}  // namespace accelscope
