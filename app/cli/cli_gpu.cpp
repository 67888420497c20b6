#include "app/cli/cli_gpu.h"

#include <iostream>

#include "app/cli/cli_common.h"
#include "core/accel/structure_kinds.h"
#include "render/gl.h"

namespace accelscope {

void add_device_options(CLI::App& cmd, DeviceOptions& o) {
    cmd.add_option("--device", o.device,
                   "cpu, or gpu: trace with the GLSL compute kernels in an EGL context (" +
                       GpuTracer::kernel_names() + ")")
        ->check(CLI::IsMember({"cpu", "gpu"}))
        ->capture_default_str();
    cmd.add_option("--gpu-schedule", o.schedule,
                   "with --device gpu: rows (one invocation per ray in image order), tiles "
                   "(8x8 pixel tiles per 64 invocations; primary rays) or persistent (a fixed "
                   "set of workgroups whose invocations fetch rays from a global counter, Aila & "
                   "Laine 2009)")
        ->check(CLI::IsMember({"rows", "tiles", "persistent"}))
        ->capture_default_str();
    cmd.add_option("--gpu-workers", o.workers,
                   "with --gpu-schedule persistent: the workgroups of 64 invocations (default " +
                       std::to_string(GpuTracer::kPersistentGroups) + ")")
        ->check(CLI::Range(1u, 1u << 20));
}

GpuTraceRequest DeviceOptions::request(Traversal traversal, uint32_t width) const {
    GpuTraceRequest r{traversal, false, *parse_gpu_schedule(schedule), width, workers};
    if (dacrt) r.method = GpuMethod::Dacrt;
    return r;
}

std::string DeviceOptions::check(StructureKind kind, Traversal traversal) const {
    return dacrt ? std::string() : check_gpu_traversal(kind, traversal);
}

int take_dacrt_traversal(StructureOptions& structure, DeviceOptions& device) {
    if (structure.traversal != kDacrtName) return kExitOk;
    if (!device.gpu()) {
        std::cerr << "--traversal dacrt runs on the GPU: add --device gpu\n";
        return kExitUsage;
    }
    if (device.schedule != "rows") {
        std::cerr << "--gpu-schedule " << device.schedule
                  << ": DACRT hands out cells, not rays; it takes no schedule\n";
        return kExitUsage;
    }
    structure.traversal.clear();
    device.dacrt = true;
    return kExitOk;
}

std::string check_gpu_traversal(StructureKind kind, Traversal traversal) {
    if (GpuTracer::has_kernel(traversal) && structure_of(traversal) == kind) return {};
    return std::string("--device gpu: no GPU kernel for ") + structure_name(kind) + " " +
           traversal_name(traversal) + " (GPU kernels: " + GpuTracer::kernel_names() + ")";
}

GpuSession::~GpuSession() {
    if (context) context->make_current();
    tracer.reset();  // its GL objects go while the context is current
}

std::optional<GpuSession> open_gpu_or_report(const Scene& scene, const Accel& accel,
                                             bool scene_only_ok) {
    std::optional<GpuSession> s = open_gpu_context_or_report();
    if (!s) return std::nullopt;
    bool has_kernel = false;
    for (Traversal t : GpuTracer::traversals()) has_kernel |= structure_of(t) == accel.kind();
    const std::string err = scene_only_ok && !has_kernel
                                ? s->tracer->upload_scene(scene, &s->upload_seconds)
                                : s->tracer->upload(scene, accel, &s->upload_seconds);
    if (!err.empty()) {
        std::cerr << "--device gpu: " << err << "\n";
        return std::nullopt;
    }
    return s;
}

std::optional<GpuSession> open_gpu_context_or_report() {
    GpuSession s;
    std::string error;
    GlContextOptions options;
    options.debug = false;
    s.context = HeadlessContext::create(options, error);
    if (!s.context) {
        std::cerr << "--device gpu: no OpenGL context: " << error << "\n";
        return std::nullopt;
    }
    s.tracer = GpuTracer::create(error);
    if (!s.tracer) {
        std::cerr << "--device gpu: " << error << "\n";
        return std::nullopt;
    }
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    s.renderer = renderer ? renderer : "unknown";
    return s;
}

}  // namespace accelscope
