#pragma once
// Ray batches for `bench` and the renderer: primary rays of the camera and one diffuse bounce.
#include "core/bvh/bvh.h"
#include "core/render/camera.h"
#include "core/scene/scene.h"

#include <vector>

namespace accelscope {

// width * height rays, row-major, y = 0 at the top.
std::vector<Ray> make_primary_rays(const Camera& camera, uint32_t width, uint32_t height);

// One cosine-distributed bounce (about the geometric normal, flipped towards the incoming ray)
// from each primary hit, offset along that normal by a distance relative to the scene size.
// Exactly as many rays as `primary`: diffuse ray i starts at hit (i mod number_of_hits), so rays
// whose primary missed are replaced by further bounces from the hits. The random direction of
// ray i depends only on (seed, i), never on thread scheduling. Empty when no primary ray hits.
std::vector<Ray> make_diffuse_rays(const Scene& scene, const Bvh& bvh,
                                   const std::vector<Ray>& primary, uint32_t seed = 1234);

}  // namespace accelscope
