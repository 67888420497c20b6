#pragma once
// The GPU LBVH (issue 18; Karras 2012; docs/algorithms.md section 10): the HLBVH-class baseline
// VBHH13 compares against, as compute passes (render/shaders/gpu_lbvh.glsl): centroid bounds
// (atomics), 30-bit Morton codes, a stable radix sort (one bit per pass), Karras's radix tree
// (each inner node on its own), depths, boxes and collapsed subtree sizes bottom-up with atomic
// flags, and the layout, every node finding its slot of the CPU builder's depth-first order by
// walking to the root. The result is the CPU LBVH's flat arrays, node for node equal to
// build_lbvh_from_keys over the same codes. Needs a current GL 4.3+ context.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/bvh/build/build_prims.h"
#include "core/bvh/build/top_down_config.h"
#include "core/bvh/bvh.h"

namespace accelscope {

struct GpuBuildReport {
    double upload_seconds = 0.0;    // the primitives' boxes up
    double gpu_seconds = 0.0;       // the passes (timer queries, or dispatch to glFinish)
    double download_seconds = 0.0;  // the nodes and the primitive order down, parents on the CPU
    bool timer_used = false;        // as GpuTraceResult: llvmpipe's queries miss its threads
    uint32_t dispatches = 0;
    // With keep_keys: the sorted keys the tree was built over (code << 32 | id).
    std::vector<uint64_t> keys;
};

class GpuLbvh {
  public:
    // Compiles the passes; nullptr and `error` (the compiler log with file and line) otherwise.
    static std::unique_ptr<GpuLbvh> create(std::string& error);
    ~GpuLbvh();
    GpuLbvh(const GpuLbvh&) = delete;
    GpuLbvh& operator=(const GpuLbvh&) = delete;

    // Reads config.max_leaf and max_depth as the CPU LBVH does. An error when a buffer would
    // exceed the GL's storage block limit (the message names it) or the GL reported one.
    std::string build(const BuildPrims& prims, const TopDownConfig& config, Bvh& out,
                      GpuBuildReport* report = nullptr, bool keep_keys = false);

    // The largest scene one build takes: its 2n - 1 output nodes (32 B each) in one storage
    // block (GL_MAX_SHADER_STORAGE_BLOCK_SIZE: 128 MiB on llvmpipe, 2 million triangles).
    static uint64_t max_primitives();

  private:
    GpuLbvh() = default;
    struct Passes;
    std::unique_ptr<Passes> passes_;
};

}  // namespace accelscope
