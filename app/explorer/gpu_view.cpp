#include "app/explorer/gpu_view.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>

#include "core/render/ray_gen.h"
#include "core/render/render_modes.h"
#include "core/render/renderer.h"
#include "render/gl.h"

namespace accelscope {

namespace {

constexpr const char* kPrefix = "gpu-";

}  // namespace

std::vector<std::string> GpuView::names(StructureKind kind) {
    std::vector<std::string> v;
    for (Traversal t : GpuTracer::traversals())
        if (structure_of(t) == kind) v.push_back(kPrefix + std::string(traversal_name(t)));
    v.emplace_back(kDacrt);
    return v;
}

std::optional<GpuTraceRequest> GpuView::request_of(StructureKind kind, const std::string& name) {
    GpuTraceRequest r;
    if (name == kDacrt) {
        r.traversal = default_traversal(kind);
        r.method = GpuMethod::Dacrt;
        return r;
    }
    for (Traversal t : GpuTracer::traversals())
        if (structure_of(t) == kind && name == kPrefix + std::string(traversal_name(t))) {
            r.traversal = t;
            return r;
        }
    return std::nullopt;
}

void GpuView::set_difference(bool on) {
    if (on == difference_) return;
    difference_ = on;
    diff_.reset();
    if (last_) next_pass_ = std::size(RaytraceJob::kPassScales) - 1;  // the full pass again
}

bool GpuView::mismatch_at(uint32_t x, uint32_t y, uint32_t w, uint32_t h) const {
    if (!diff_ || w != diff_width_ || h != diff_height_ || x >= w || y >= h) return false;
    return diff_->mismatch[size_t(y) * w + x] != HitMismatch::None;
}

bool GpuView::done() const { return last_ && next_pass_ >= std::size(RaytraceJob::kPassScales); }

std::optional<RaytracePass> GpuView::update(const Accel& accel, const RenderSettings& settings,
                                            const GpuTraceRequest& request, bool full_now,
                                            MessageLog& log, std::string& error) {
    if (!tracer_ && create_error_.empty()) {
        tracer_ = GpuTracer::create(create_error_);
        if (!tracer_) log.error("GPU tracer: " + create_error_);
    }
    if (!tracer_) {
        error = "GPU tracer unavailable: " + create_error_;
        return std::nullopt;
    }
    const bool dacrt = request.method == GpuMethod::Dacrt;
    if (dacrt ? !scene_uploaded_ : uploaded_ != accel.data()) {
        const std::string err = dacrt ? tracer_->upload_scene(scene_, &upload_seconds_)
                                      : tracer_->upload(scene_, accel, &upload_seconds_);
        uploaded_ = nullptr;
        scene_uploaded_ = false;
        if (!err.empty()) {
            error = err;
            return std::nullopt;
        }
        uploaded_ = dacrt ? nullptr : accel.data();
        scene_uploaded_ = true;  // a structure's upload has the triangles too
        last_.reset();
        char line[96];
        std::snprintf(line, sizeof line, "uploaded the %s to the GPU in %.4f s",
                      dacrt ? "triangles" : "structure", upload_seconds_);
        log.info(line);
    }
    if (!last_ || !same_image(*last_, settings) || last_method_ != request.method) {
        last_ = settings;
        last_method_ = request.method;
        next_pass_ = 0;
        diff_.reset();
    }
    constexpr size_t kPasses = std::size(RaytraceJob::kPassScales);
    if (full_now) next_pass_ = kPasses - 1;
    // Skip passes smaller than a pixel across, as the CPU job does.
    while (next_pass_ + 1 < kPasses && (settings.width < RaytraceJob::kPassScales[next_pass_] ||
                                        settings.height < RaytraceJob::kPassScales[next_pass_]))
        ++next_pass_;
    if (next_pass_ >= kPasses) return std::nullopt;  // the full pass is already shown
    const uint32_t scale = RaytraceJob::kPassScales[next_pass_++];
    RenderSettings pass = settings;
    pass.width = std::max(1u, settings.width / scale);
    pass.height = std::max(1u, settings.height / scale);
    const std::vector<Ray> rays = make_primary_rays(pass.camera, pass.width, pass.height);
    GpuTraceResult out;
    GpuTraceRequest req = request;
    req.dacrt_counts = is_heatmap(settings.mode);  // DACRT counts each ray's tests with atomics
    if (const std::string err = tracer_->trace(rays, req, out); !err.empty()) {
        error = err;
        return std::nullopt;
    }
    std::vector<PixelSample> samples(rays.size());
    for (size_t i = 0; i < rays.size(); ++i)
        samples[i] = {out.hits[i].t, out.hits[i].prim, out.box_tests[i], out.prim_tests[i]};
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    kernel_ = std::string("gpu ") + (dacrt ? "dacrt" : traversal_name(request.traversal)) + " on " +
              (renderer ? renderer : "the GPU");
    char info[200];
    if (dacrt)
        std::snprintf(info, sizeof info,
                      "dacrt: %u cells in %u batches, %.1f cell and %.1f triangle tests per ray, "
                      "no structure traversed",
                      out.dacrt.tasks, out.dacrt.batches,
                      double(out.dacrt.box_tests) / double(std::max<size_t>(rays.size(), 1)),
                      double(out.dacrt.prim_tests) / double(std::max<size_t>(rays.size(), 1)));
    else
        std::snprintf(info, sizeof info, "structure uploaded in %.4f s", upload_seconds_);
    info_ = info;
    // Mrays/s of the View panel: the tracing itself (timer queries or glFinish).
    RaytracePass done{render_samples(scene_, pass, samples, out.gpu_seconds()), scale};
    if (difference_ && scale == 1) {
        // The same rays through the CPU's default traversal of the kind, on all threads.
        const Traversal cpu = default_traversal(accel.kind());
        compared_with_ = traversal_name(cpu);
        std::vector<Hit> cpu_hits(rays.size());
        const Triangle* tris = scene_.triangles.data();
        tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 4096),
                          [&](const tbb::blocked_range<size_t>& r) {
                              intersect_closest_batch(accel, cpu, tris, rays.data() + r.begin(),
                                                      cpu_hits.data() + r.begin(), r.size());
                          });
        diff_ = compare_hits(out.hits, cpu_hits, done.result.image);
        diff_width_ = pass.width;
        diff_height_ = pass.height;
        done.result.image = diff_->image;
    }
    return done;
}

}  // namespace accelscope
