#pragma once
// The BVH builders' ids (rows of builders.h), apart so the settings can name one without the
// table.
#include <cstdint>

namespace accelscope {

enum class BvhBuilder : uint8_t {
    MedianSpatial,  // split the centroid box at the middle of its longest axis
    MedianObject,   // split the centroid-sorted list in half on the longest axis
    SweepSah,       // full sweep over all centroid-sorted positions on all three axes
    BinnedSah,      // Wald 2007 binning, parallel top levels (the default)
    InsertionOpt,   // BHH13: the tree of `insertion_from`, optimised by re-insertions
    Incremental,    // BHH15: primitives inserted one by one, with global BHH13 updates
    Lbvh,           // Karras 2012: Morton codes, radix tree, leaves collapsed to max-leaf
    GpuLbvh,        // the same tree built by compute passes on the GPU (gpu_bvh_backend.h)
    GpuSah,         // VBHH13: binned SAH built on the GPU through a task pool
};
}  // namespace accelscope
