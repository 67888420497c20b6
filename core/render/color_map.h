#pragma once
// Colours the renderer derives from numbers: the heatmap colour map and id hash colours.
#include <cstdint>

#include "core/render/image.h"

namespace accelscope {

// Viridis (van der Walt and Smith, matplotlib 2015): perceptually uniform and monotonic in
// lightness, so a heatmap reads the same in grey and to colour-blind viewers. x is clamped to
// [0,1].
Rgba8 viridis(float x);

// A well-spread, never-dark opaque colour for an id (primitive, mesh): neighbouring ids get
// unrelated colours so adjacent triangles stay distinguishable.
Rgba8 hash_color(uint32_t id);

}  // namespace accelscope
