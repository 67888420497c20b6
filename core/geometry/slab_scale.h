#pragma once
// Multiplying t_far by 1 + 2*gamma(3) makes the float slab test conservative (Ize 2013, sec. 3.3),
// so a ray grazing a box the exact arithmetic would hit is never culled. Plain constant, no GLM:
// the SIMD kernels (core/wide/simd/) use it too.
namespace accelscope {
inline constexpr float kSlabFarScale =
    1.0f + 2.0f * (3.0f * 0.5f * 1.1920929e-7f) / (1.0f - 3.0f * 0.5f * 1.1920929e-7f);
}  // namespace accelscope
