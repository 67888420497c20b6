#pragma once
// The GPU ray tracer (issue 16): GLSL compute kernels (render/shaders/trace_*.glsl) over the
// active structure's own flat arrays (its adapter's gpu_arrays(), uploaded as they are) and the
// scene's triangles, one invocation per ray. The kernels follow the CPU traversals test for test
// with the CPU's watertight triangle test and tie rule, so hits and per-ray counts are the CPU's
// (t within the GPU's division precision where it is not IEEE). Needs a current GL 4.5 context
// (EGL surfaceless for the CLI and tests, the window's in the explorer).
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/accel/accel.h"
#include "core/accel/traversals.h"
#include "core/geometry/ray.h"
#include "core/scene/scene.h"
#include "render/gpu_dacrt.h"

namespace accelscope {

// How rays are handed to invocations: in the ray array's order (an image's rows), in 8 x 8
// pixel tiles of an image `image_width` rays wide, so a workgroup's rays are neighbours, or to
// persistent threads (Aila & Laine 2009): a fixed set of workgroups whose invocations fetch
// rays from a global counter until none are left.
enum class GpuSchedule : uint8_t { Rows, Tiles, Persistent };

// What traces the rays: the uploaded structure's kernel for `traversal`, or divide-and-conquer ray
// tracing (Mora 2011 through VBHH13's task pool, render/gpu_dacrt.h), which needs only the
// scene's triangles and partitions them with the rays, no structure stored.
enum class GpuMethod : uint8_t { Traversal, Dacrt };

struct GpuTraceRequest {
    Traversal traversal = Traversal::Stack;
    bool any_hit = false;  // any hit: hits[i].prim is the first primitive found, or none
    GpuSchedule schedule = GpuSchedule::Rows;
    uint32_t image_width = 0;                 // Tiles: the rays are an image this wide, row-major
    uint32_t persistent_groups = 0;           // Persistent: workgroups of 64 (0: kPersistentGroups)
    GpuMethod method = GpuMethod::Traversal;  // Dacrt: the schedule and traversal do not apply
    // Dacrt: each ray's tests counted (atomics; off, the counts are 0 and only the totals of
    // GpuTraceResult::dacrt are kept), and the rays per pool run to start with (0: the most).
    bool dacrt_counts = true;
    uint32_t dacrt_batch = 0;
    uint32_t dacrt_records = 0;  // tests: task records to start with (0: enough for most)
};

const char* gpu_schedule_name(GpuSchedule s);  // "rows", "tiles", "persistent"
std::optional<GpuSchedule> parse_gpu_schedule(std::string_view name);

struct GpuTraceResult {
    std::vector<Hit> hits;
    std::vector<uint32_t> box_tests, prim_tests;  // per ray, counted as CountingObserver counts
    double timer_seconds = 0.0;                   // the dispatches, from GL timer queries
    double dispatch_seconds = 0.0;  // the dispatches up to glFinish, by the CPU's clock
    double wall_seconds = 0.0;      // rays up, dispatches, results down
    // The tracing time: the timer queries', unless they measured under a tenth of the dispatch
    // (llvmpipe's time-elapsed queries do not cover its compute threads), then the dispatch's.
    bool timer_used = false;
    uint32_t persistent_rounds = 0;  // Persistent: the most dispatches a chunk of rays took
    GpuDacrtReport dacrt;            // Dacrt: its pool runs and test totals (the last chunk's)
    double gpu_seconds() const { return timer_used ? timer_seconds : dispatch_seconds; }
};

class GpuTracer {
  public:
    // Compiles the kernels in the current context. nullptr and error (with the shader log, its
    // file and line) when a kernel does not compile or the context lacks compute shaders.
    static std::unique_ptr<GpuTracer> create(std::string& error);
    // The same with explicit sources of the common part and of every kernel (the tests of the
    // error path; an empty `kernel`: each kernel's own); messages name the files and lines.
    static std::unique_ptr<GpuTracer> create_from(const std::string& common,
                                                  const std::string& kernel, std::string& error);
    static const char* common_source();  // render/shaders/trace_common.glsl
    ~GpuTracer();
    GpuTracer(const GpuTracer&) = delete;
    GpuTracer& operator=(const GpuTracer&) = delete;

    // The traversals with a GPU kernel: BVH stack and stackless, the wide BVHs' reference
    // ("scalar", whose order the SIMD kernels share), the grid's dda and all six kd-tree
    // traversals, in the kernel table's order; "bvh stack, ...".
    static std::span<const Traversal> traversals();
    static bool has_kernel(Traversal t);
    static std::string kernel_names();

    // Uploads the scene's triangles and the structure's arrays. An error (and nothing kept) when
    // the kind has no GPU kernel yet or an array exceeds GL_MAX_SHADER_STORAGE_BLOCK_SIZE (the
    // message names the array, its size and the limit). Returns the seconds the upload took.
    std::string upload(const Scene& scene, const Accel& accel, double* seconds = nullptr);
    // Only the scene's triangles: enough for GpuMethod::Dacrt.
    std::string upload_scene(const Scene& scene, double* seconds = nullptr);

    // Traces the rays (in dispatches of kChunk) with the requested kernel, or by DACRT. An error
    // when nothing is uploaded, the traversal has no kernel or is not of the uploaded kind, or a
    // ray's loop ran out of steps (the shader marks it; never a silently missing hit).
    std::string trace(std::span<const Ray> rays, const GpuTraceRequest& request,
                      GpuTraceResult& out);

    static constexpr size_t kChunk = size_t(1) << 20;  // rays per dispatch (64 MiB of rays)
    // The persistent schedule's default workgroups of 64: about what a large GPU keeps resident
    // (an H100: 132 SMs x 16 groups of 64 at 1024 threads per SM); `--gpu-workers` sets it.
    static constexpr uint32_t kPersistentGroups = 2048;

    struct Program;  // one compiled kernel (gpu_tracer.cpp)

  private:
    GpuTracer() = default;
    template <class Dispatch>
    std::string run_pool(size_t n, uint32_t groups, std::vector<uint32_t>& hits,
                         Dispatch&& dispatch);
    std::string upload_triangles(const Scene& scene);
    void stage_chunk(std::span<const Ray> rays);  // packed rays up; hits and counts sized
    std::string trace_dacrt(std::span<const Ray> rays, const GpuTraceRequest& request,
                            GpuTraceResult& out);
    // Copies the chunk's hits and counts (n from `first` on) into `out`; an error for a marked ray.
    std::string take_results(size_t first, size_t n, const std::vector<uint32_t>& hits,
                             GpuTraceResult& out);

    std::vector<std::unique_ptr<Program>> programs_;    // one per kernel row
    std::vector<std::unique_ptr<Program>> persistent_;  // their persistent variants, on first use
    std::string common_, kernel_;  // the sources (kernel_: the override of create_from)
    uint32_t last_rounds_ = 0;
    unsigned buffers_[9] = {};  // gpu_tracer.cpp's Buffer: rays, tris, nodes, ... voxels, pool
    unsigned query_ = 0;
    Accel structure_;
    uint32_t triangles_ = 0;  // uploaded, with their bounds
    bool scene_uploaded_ = false;
    Aabb bounds_;
    std::unique_ptr<GpuDacrt> dacrt_;  // on first use
};

}  // namespace accelscope
