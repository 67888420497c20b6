#pragma once
// One entry point for every BVH builder: the CLI, the GUI, benchmarks and tests all call this.
#include "core/bvh/build_params.h"
#include "core/bvh/bvh.h"
#include "core/job.h"
#include "core/scene/scene.h"

namespace accelscope {

// Builds the BVH of params.builder over the scene's triangles. Returns an empty Bvh when the
// scene is empty or the job was stopped. params must be valid (see validate()).
Bvh build_bvh(const Scene& scene, const BvhBuildParams& params, const JobControl& job = {});

}  // namespace accelscope
