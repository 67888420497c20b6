#pragma once
// The GPU BVH builders (issue 18: gpu-lbvh) are rows of the builder table like every other
// (builders.cpp), so the CLI, the Structure panel, BHH13's --from and the reports take them as
// they are; their code needs OpenGL, which core does not link, so the program registers it at
// start (render/gpu_bvh_builders.h register_gpu_bvh_builders()). Without it the rows are there
// and say why they cannot build.
#include <cstdint>
#include <string>

#include "core/bvh/build/builder_id.h"

namespace accelscope {

struct Bvh;
struct BuildPrims;
struct BvhBuildParams;
struct BvhBuildLog;
struct JobControl;

struct GpuBvhBackend {
    // "" when the GPU builders can run (a context was made and their passes compiled), else why
    // not; asked once and remembered by the backend.
    std::string (*problem)() = nullptr;
    // The most primitives one build takes (the GL's storage block limit).
    uint64_t (*max_primitives)() = nullptr;
    // Builds the tree of `builder`; "" or the error (out empty). `log` (may be null) gets the
    // GPU's times.
    std::string (*build)(BvhBuilder builder, const BuildPrims& prims, const BvhBuildParams& p,
                         const JobControl& job, Bvh& out, BvhBuildLog* log) = nullptr;
};

// gpu-sah's bins sit in a workgroup's shared memory (render/shaders/gpu_sah.glsl MAX_BINS).
constexpr uint32_t kGpuSahMaxBins = 32;

void register_gpu_bvh_backend(const GpuBvhBackend& backend);
const GpuBvhBackend* gpu_bvh_backend();  // null until registered

// "" when the GPU builder `b` can build here (over `triangles`, when given), else the message
// naming it ("gpu-lbvh: ...").
std::string gpu_builder_problem(BvhBuilder b, uint64_t triangles = 0);

}  // namespace accelscope
