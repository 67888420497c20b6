#include "core/bvh/build/gpu_bvh_backend.h"

#include <atomic>

#include "core/bvh/build/builders.h"

namespace accelscope {

namespace {

std::atomic<const GpuBvhBackend*> g_backend{nullptr};

}  // namespace

void register_gpu_bvh_backend(const GpuBvhBackend& backend) {
    static GpuBvhBackend kept;
    kept = backend;
    g_backend = &kept;
}

const GpuBvhBackend* gpu_bvh_backend() { return g_backend.load(); }

std::string gpu_builder_problem(BvhBuilder b, uint64_t triangles) {
    const std::string name = builder_name(b);
    const GpuBvhBackend* g = gpu_bvh_backend();
    if (!g) return name + ": runs on the GPU, and this program has no GPU builders linked";
    if (std::string p = g->problem(); !p.empty()) return name + ": " + p;
    if (triangles > g->max_primitives())
        return name + ": " + std::to_string(triangles) + " triangles are more than one GPU build " +
               "takes here (" + std::to_string(g->max_primitives()) +
               ", GL_MAX_SHADER_STORAGE_BLOCK_SIZE)";
    return {};
}

}  // namespace accelscope
