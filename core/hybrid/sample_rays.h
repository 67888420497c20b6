#pragma once
// The ray samples of the hybrid decision (see HybridRayKind in hybrid_params.h).
#include <cstdint>
#include <vector>

#include "core/hybrid/hybrid_params.h"
#include "core/scene/scene.h"

namespace accelscope {

// n random rays for the box (the distribution of tests/support/ray_sampling.h random_rays,
// bit-identical for the same seed).
std::vector<Ray> hybrid_random_rays(const Aabb& bounds, size_t n, uint32_t seed);

// Image size of about n pixels with aspect 16:10 (w * h may differ from n by rounding).
void primary_image_size(uint64_t n, uint32_t& width, uint32_t& height);

// The rays of the kind: random (n rays exactly) or the benchmark camera's primary rays of a
// primary_image_size(n) image.
std::vector<Ray> hybrid_sample_rays(const Aabb& bounds, HybridRayKind kind, size_t n,
                                    uint32_t seed);

}  // namespace accelscope
