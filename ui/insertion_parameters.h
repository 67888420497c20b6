#pragma once
// The BHH13 / BHH15 parameters (ALGORITHMS.md sections 5 and 6), drawn where they are edited: the
// Structure panel (for the insertion-opt and incremental builders) and the Replay panel (for what
// it records).
#include "core/bvh/build/build_params.h"

namespace accelscope {

struct InsertionParamsShown {
    bool from = false;         // insertion-opt: the builder of the starting tree
    bool incremental = false;  // BHH15: order, seed, update schedule
    bool parallel = false;     // BHH15: the parallel variant
};

void draw_insertion_parameters(BvhBuildParams& p, InsertionParamsShown shown);

}  // namespace accelscope
