#pragma once
// The HKH11 constants `choose` and the explorer's Hybrid panel use when none are given (see the
// .cpp for the calibration command and the machine they describe).
#include "core/hybrid/hybrid_constants.h"

namespace accelscope {

HybridConstants default_hybrid_constants();

}  // namespace accelscope
