#pragma once
// The figures a wide BVH reports like every structure (docs/algorithms.md section 1 for the
// cost): its SAH cost counts one K_T per inner node entered (all its child boxes in one test)
// and one K_I per triangle block of a leaf (its W triangles in one test).
#include <cstdint>

#include "core/cost/sah_cost.h"
#include "core/wide/wide_bvh.h"

namespace accelscope {

struct WideStats {
    int width = 4;
    uint64_t inner = 0, leaves = 0, blocks = 0, prims = 0;
    uint32_t depth = 0;
    double sah_cost = 0.0;
    double lane_fill = 0.0;     // used child lanes / (inner nodes * W)
    double block_fill = 0.0;    // triangles / (blocks * W)
    uint64_t memory_bytes = 0;  // nodes and blocks (what the kernels read)
    double bytes_per_node = 0.0, bytes_per_triangle = 0.0;
};

template <int W>
WideStats compute_wide_stats(const WideBvh<W>& b, const SahCost& cost);

}  // namespace accelscope
