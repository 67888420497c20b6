#pragma once
// Batch tracing and timing used by the hybrid calibration and decision: rays in parallel chunks of
// 256 over oneTBB (like `bench`), closest hit, the grid with one GridMailbox per thread.
#include <tbb/enumerable_thread_specific.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "core/bvh/bvh.h"
#include "core/grid/grid.h"
#include "core/grid/grid_traverse.h"
#include "core/scene/scene.h"

namespace accelscope {

// Keeps the per-thread mailboxes across passes, so only the first pass pays for their allocation.
class GridBatchTracer {
  public:
    GridBatchTracer(const Grid& grid, const Scene& scene) : grid_(grid), scene_(scene) {}
    void trace(const std::vector<Ray>& rays, std::vector<Hit>& hits);

  private:
    const Grid& grid_;
    const Scene& scene_;
    tbb::enumerable_thread_specific<GridMailbox> mailboxes_;
};

// The hierarchy: BVH, distance-ordered stack traversal (core/bvh/traverse/traverse_stack.h).
void trace_bvh_batch(const Bvh& bvh, const Scene& scene, const std::vector<Ray>& rays,
                     std::vector<Hit>& hits);

// Seconds of the best of `repeats` timed calls of f, after one untimed warm-up when `warm_up`.
double time_best(const std::function<void()>& f, uint32_t repeats, bool warm_up = true);

// Seconds of one call of f.
double time_once(const std::function<void()>& f);

// Builds: the best of up to `repeats` timed calls (no warm-up: the first call is a real build),
// stopping after a call longer than half a second (big builds are far above the timer's noise).
double time_build_best(const std::function<void()>& build, uint32_t repeats);

}  // namespace accelscope
