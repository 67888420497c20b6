#pragma once
// `--device cpu|gpu` of render and bench: with gpu, a headless EGL context (no window, no display)
// and the GPU tracer (render/gpu_tracer.h) with the scene and the structure uploaded.
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/cli_structure.h"
#include "core/accel/accel.h"
#include "core/accel/traversals.h"
#include "core/scene/scene.h"
#include "render/gl_context.h"
#include "render/gpu_tracer.h"

namespace accelscope {

// --device cpu|gpu, --gpu-schedule rows|tiles|persistent and --gpu-workers N.
struct DeviceOptions {
    std::string device = "cpu";
    std::string schedule = "rows";
    uint32_t workers = 0;  // persistent: workgroups (0: GpuTracer::kPersistentGroups)
    bool dacrt = false;    // `--traversal dacrt` (take_dacrt_traversal)
    bool gpu() const { return device == "gpu"; }
    // The request for `traversal` over an image `width` rays wide (the tiles need it); with
    // dacrt, DACRT's.
    GpuTraceRequest request(Traversal traversal, uint32_t width) const;
    // Empty when the request can run: DACRT, or `traversal` of `kind` has a GPU kernel;
    // otherwise the usage message naming the kernels.
    std::string check(StructureKind kind, Traversal traversal) const;
};
void add_device_options(CLI::App& cmd, DeviceOptions& options);

// `--traversal dacrt` of bench and render: moved from `structure` (whose kind is still built,
// for the CPU's rows) into `device`. kExitUsage (and the message) without --device gpu, or
// with a --gpu-schedule other than rows (DACRT hands out no rays).
int take_dacrt_traversal(StructureOptions& structure, DeviceOptions& device);

// Empty when `traversal` of `kind` has a GPU kernel; otherwise the usage message naming them.
std::string check_gpu_traversal(StructureKind kind, Traversal traversal);

struct GpuSession {
    std::unique_ptr<HeadlessContext> context;  // first: destroyed last
    std::unique_ptr<GpuTracer> tracer;
    std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    double upload_seconds = 0.0;
    ~GpuSession();
    GpuSession() = default;
    GpuSession(GpuSession&&) = default;
};

// The context, the compiled kernels and the upload; prints what failed and returns nothing.
// With `scene_only_ok` (DACRT), a kind without GPU kernels uploads just the triangles.
std::optional<GpuSession> open_gpu_or_report(const Scene& scene, const Accel& accel,
                                             bool scene_only_ok = false);
// The context and the kernels, nothing uploaded (`sweep --device gpu` uploads every setting).
std::optional<GpuSession> open_gpu_context_or_report();

}  // namespace accelscope
