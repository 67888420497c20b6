#pragma once
// The ray-traced view on the GPU (issue 16): the View panel's "gpu-stack" / "gpu-stackless"
// tracers run the GLSL compute kernels (render/gpu_tracer.h) in the window's own context, on the
// UI thread, one progressive pass per frame (1/8, 1/2, then full resolution, as the CPU job
// does), shaded as the CPU shades (render_samples), heatmaps from the kernel's counts. The
// active structure is uploaded again whenever it changes, and the upload's cost is reported.
// "gpu-dacrt" (issue 18) traces by divide-and-conquer through the task pool for every kind:
// only the scene's triangles are uploaded, no structure is traversed.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/accel/accel.h"
#include "core/render/hit_difference.h"
#include "core/render/raytrace_job.h"
#include "core/render/render_settings.h"
#include "core/scene/scene.h"
#include "render/gpu_tracer.h"
#include "ui/message_log.h"

namespace accelscope {

class GpuView {
  public:
    explicit GpuView(const Scene& scene) : scene_(scene) {}

    // The tracer names offered for a structure of `kind` ("gpu-stack", "gpu-stackless" for a
    // BVH, "gpu-scalar" for BVH4/8: the wide reference traversal; none for kinds without
    // kernels; "gpu-dacrt" for every kind) and the request a name runs on that kind.
    static constexpr const char* kDacrt = "gpu-dacrt";
    static std::vector<std::string> names(StructureKind kind);
    static std::optional<GpuTraceRequest> request_of(StructureKind kind, const std::string& name);

    // Traces the next pass of `settings` over `accel` (a new request starts at the coarsest;
    // `full_now`: the full-resolution pass at once, for headless screenshots). Returns the pass
    // finished in this call. On failure returns nothing and sets error (the kernels do not
    // compile, the context has no compute, the upload is refused); messages go to `log`.
    std::optional<RaytracePass> update(const Accel& accel, const RenderSettings& settings,
                                       const GpuTraceRequest& request, bool full_now,
                                       MessageLog& log, std::string& error);
    void reset() { last_.reset(); }
    // What the last pass ran on: "gpu stack on llvmpipe (LLVM 15.0.6, 256 bits)".
    const std::string& kernel() const { return kernel_; }
    double upload_seconds() const { return upload_seconds_; }
    // The View panel's line about the last pass: the upload, or DACRT's cells and tests.
    const std::string& info() const { return info_; }
    bool done() const;  // the full-resolution pass of the current request is shown

    // The difference view: the full-resolution pass also traced by the CPU's default traversal
    // of the kind and shown as compare_hits' image. Changing it traces the last pass again.
    void set_difference(bool on);
    // The last difference (nullptr: none shown) and whether view pixel (x, y) of a w x h view
    // is a mismatch there (a click on one opens its ray in the stepper).
    const HitDifference* difference() const { return diff_ ? &*diff_ : nullptr; }
    bool mismatch_at(uint32_t x, uint32_t y, uint32_t w, uint32_t h) const;
    const char* compared_with() const { return compared_with_; }

  private:
    const Scene& scene_;
    std::unique_ptr<GpuTracer> tracer_;
    std::string create_error_;        // kept: the kernels are compiled once
    const void* uploaded_ = nullptr;  // the structure uploaded (nullptr: none, or DACRT's scene)
    bool scene_uploaded_ = false;
    double upload_seconds_ = 0.0;
    std::optional<RenderSettings> last_;
    GpuMethod last_method_ = GpuMethod::Traversal;
    std::string info_;
    size_t next_pass_ = 0;  // index into RaytraceJob::kPassScales
    std::string kernel_;
    bool difference_ = false;
    std::optional<HitDifference> diff_;
    uint32_t diff_width_ = 0, diff_height_ = 0;
    const char* compared_with_ = "";
};

}  // namespace accelscope
