// `accelscope render [SCENE] [--mode M] [--width W --height H] [build options]
//  [--structure bvh|kdtree|grid] [--traversal NAME] [--threads N] [--device cpu|gpu] --out PNG`:
//  builds the structure, renders the scene from the benchmark camera on the CPU (core render(),
//  the same renderer the GUI's CPU view uses) or with the GPU kernels, and writes a PNG.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/cli_common.h"
#include "app/cli/cli_gpu.h"
#include "app/cli/cli_ray_options.h"
#include "app/cli/cli_structure.h"
#include "app/cli/commands.h"
#include "app/write_png.h"
#include "core/accel/structure_kinds.h"
#include "core/exec/memory_budget.h"
#include "core/render/ray_gen.h"
#include "core/render/renderer.h"

namespace accelscope {

namespace {

// From this size on, render says what it will cost before it starts (4096 x 4096).
constexpr uint64_t kLargeRenderPixels = uint64_t(1) << 24;

struct RenderCommandOptions {
    std::string scene;
    BuildOptions build;
    unsigned threads = 0;
    std::string mode = render_mode_name(RenderMode::Shaded);
    StructureOptions structure;
    RayOptions ray;
    RenderSettings settings;
    bool no_legend = false;
    std::string out;
    DeviceOptions device;
};

void print_render_report(const RenderCommandOptions& o, const Scene& scene, const RenderResult& r,
                         const std::string& structure, double build_seconds) {
    const RenderSettings& s = o.settings;
    std::printf("scene      %s (%zu triangles)\n", scene_display_name(o.scene).c_str(),
                scene.size());
    std::printf("structure  %s, built in %.4f s\n", structure.c_str(), build_seconds);
    if (o.device.gpu())
        std::printf("render     %s %u x %u, %s, gpu\n", render_mode_name(s.mode), s.width, s.height,
                    o.device.dacrt
                        ? "dacrt (no structure traversed)"
                        : (traversal_name(s.traversal) + std::string(" traversal")).c_str());
    else
        std::printf("render     %s %u x %u, %s traversal, %u threads\n", render_mode_name(s.mode),
                    s.width, s.height, traversal_name(s.traversal), effective_threads());
    std::printf("time       %.4f s, %llu rays (%.1f%% hit), %.2f Mrays/s\n", r.seconds,
                static_cast<unsigned long long>(r.rays),
                r.rays ? 100.0 * double(r.hits) / double(r.rays) : 0.0, r.mrays_per_second());
    if (is_heatmap(s.mode)) {
        std::printf("heatmap    %s: max %u, mean %.2f, colour scale 0..%u\n", heatmap_label(s.mode),
                    r.max_count,
                    r.rays ? double(s.mode == RenderMode::BoxTests ? r.box_tests : r.prim_tests) /
                                 double(r.rays)
                           : 0.0,
                    r.heatmap_scale);
    }
    std::printf("wrote      %s\n", o.out.c_str());
}

// Bytes a render of `s` holds at its peak, for the memory check: while tracing, one PixelSample
// (16 bytes) per pixel, then the RGBA8 image (4) and the heatmap modes' counts (4) made from them;
// while writing the PNG, the image, stb's filtered copy of it (4) and its compressed stream,
// grown by doubling (up to 8 while it copies). Measured at 8192 x 8192 shaded with a 200k-triangle
// sphere: peak RSS 1.28 GiB, of which ~1.25 GiB for the image (estimate 1.25 GiB).
uint64_t render_peak_bytes(const RenderSettings& s) {
    const uint64_t pixels = uint64_t(s.width) * s.height;
    const uint64_t counts = is_heatmap(s.mode) ? 4 : 0;
    return pixels * std::max<uint64_t>(16 + 4 + counts, 4 + counts + 4 + 8);
}

// Large requests (16 M pixels and more) say what they will cost before any work; a request
// above the memory available is refused with the estimate and what the machine has.
bool check_render_cost(const RenderSettings& s) {
    const uint64_t pixels = uint64_t(s.width) * s.height;
    const uint64_t bytes = render_peak_bytes(s);
    std::string what = "render --width ";
    what.append(std::to_string(s.width)).append(" --height ").append(std::to_string(s.height));
    what.append(" (").append(std::to_string(pixels)).append(" pixels: samples, image, ");
    if (is_heatmap(s.mode)) what.append("counts, ");
    what.append("PNG encoding)");
    if (const std::string err = check_memory(what, bytes); !err.empty()) {
        std::cerr << err << "\n";
        return false;
    }
    if (pixels >= kLargeRenderPixels)
        std::fprintf(stderr,
                     "render: %u x %u = %llu pixels, %llu primary rays, about %s for the image "
                     "and its PNG; Ctrl-C stops it\n",
                     s.width, s.height, static_cast<unsigned long long>(pixels),
                     static_cast<unsigned long long>(pixels), format_bytes(bytes).c_str());
    return true;
}

// --device gpu: every primary ray through the GPU kernel at once, then shaded as the CPU render
// shades (render_samples), heatmaps from the kernel's own counts.
std::optional<RenderResult> render_on_gpu(const Scene& scene, const Accel& accel,
                                          const RenderSettings& s, const DeviceOptions& device) {
    std::optional<GpuSession> session = open_gpu_or_report(scene, accel, device.dacrt);
    if (!session) return std::nullopt;
    const std::vector<Ray> rays = make_primary_rays(s.camera, s.width, s.height);
    GpuTraceResult out;
    if (const std::string err =
            session->tracer->trace(rays, device.request(s.traversal, s.width), out);
        !err.empty()) {
        std::cerr << "--device gpu: " << err << "\n";
        return std::nullopt;
    }
    std::vector<PixelSample> samples(rays.size());
    for (size_t i = 0; i < rays.size(); ++i)
        samples[i] = {out.hits[i].t, out.hits[i].prim, out.box_tests[i], out.prim_tests[i]};
    std::printf("gpu        %s, traced in %.4f s (%s)\n", session->renderer.c_str(),
                out.gpu_seconds(), out.timer_used ? "timer queries" : "glFinish");
    return render_samples(scene, s, samples, out.wall_seconds);
}

}  // namespace

void add_render_command(CLI::App& app, CommandResult& result) {
    auto opts = std::make_shared<RenderCommandOptions>();
    RenderSettings& s = opts->settings;
    CLI::App* cmd = app.add_subcommand(
        "render", "render a scene from the benchmark camera on the CPU and write a PNG");
    add_scene_argument(*cmd, opts->scene);
    cmd->add_option("--mode", opts->mode, "what each pixel shows: " + render_mode_names())
        ->capture_default_str();
    cmd->add_option("--width", s.width,
                    "image width in pixels (1.." + std::to_string(RenderSettings::kMaxSize) + ")")
        ->capture_default_str();
    cmd->add_option("--height", s.height,
                    "image height in pixels (1.." + std::to_string(RenderSettings::kMaxSize) + ")")
        ->capture_default_str();
    cmd->add_option("--tile", s.tile,
                    "tile edge in pixels, the unit of parallel work (1.." +
                        std::to_string(RenderSettings::kMaxTile) + ")")
        ->capture_default_str();
    cmd->add_option("--heatmap-max", s.heatmap_max,
                    "heatmap modes: count at the top of the colour scale, so images are "
                    "comparable (0 = the image's maximum)")
        ->capture_default_str();
    cmd->add_flag("--no-legend", opts->no_legend,
                  "heatmap modes: leave the colour bar and its scale out of the image");
    cmd->add_option("--out", opts->out, "PNG file to write")->required();
    add_build_options(*cmd, opts->build);
    add_structure_options(*cmd, opts->structure, true);
    add_ray_options(*cmd, opts->ray);
    add_threads_option(*cmd, opts->threads);
    add_device_options(*cmd, opts->device);

    cmd->callback([opts, &result] {
        AccelBuildParams params;
        RenderSettings& settings = opts->settings;
        int rc = resolve_build_options(opts->build);
        if (rc == kExitOk) rc = take_dacrt_traversal(opts->structure, opts->device);
        if (rc == kExitOk)
            rc = resolve_structure_options(opts->structure, opts->build, params,
                                           &settings.traversal);
        if (rc == kExitOk) rc = apply_isa_option(opts->ray);
        if (const std::string err = check_camera_option(opts->ray.camera);
            rc == kExitOk && !err.empty()) {
            std::cerr << err << "\n";
            rc = kExitUsage;
        }
        if (rc != kExitOk) {
            result.exit_code = rc;
            return;
        }
        if (opts->device.gpu()) {
            if (const std::string err = opts->device.check(params.kind, settings.traversal);
                !err.empty()) {
                std::cerr << err << "\n";
                result.exit_code = kExitUsage;
                return;
            }
        }
        const auto mode = parse_render_mode(opts->mode);
        if (!mode) {
            std::cerr << "mode = " << opts->mode
                      << " is not a render mode; valid modes: " << render_mode_names() << "\n";
            result.exit_code = kExitUsage;
            return;
        }
        settings.mode = *mode;
        settings.legend = !opts->no_legend;
        // The camera is set from the scene below; validate the rest before loading anything.
        settings.camera = Camera::benchmark(Aabb{glm::vec3(0.0f), glm::vec3(1.0f)});
        if (const std::string err = validate(settings); !err.empty()) {
            std::cerr << err << "\n";
            result.exit_code = kExitUsage;
            return;
        }
        // The image's cost is known before anything is loaded: refused or announced up front.
        if (!check_render_cost(settings)) {
            result.exit_code = kExitFailure;
            return;
        }
        const ThreadLimit limit(opts->threads);
        const auto scene = load_scene_or_report(opts->scene);
        if (!scene) {
            result.exit_code = kExitFailure;
            return;
        }
        if (scene->size() == 0) {
            // The benchmark camera is defined by the scene bounds, which an empty scene lacks.
            std::cerr << scene_display_name(opts->scene) << ": no triangles to render\n";
            result.exit_code = kExitFailure;
            return;
        }
        settings.camera = *camera_or_report(opts->ray, scene->bounds);  // checked above
        if (const int fits = check_build_memory_or_report(*scene, params)) {
            result.exit_code = fits;
            return;
        }
        const TimedAccel built = build_accel_with_progress(*scene, params);
        if (interrupted()) {
            result.exit_code = kExitInterrupted;  // run_cli says so
            return;
        }
        RenderResult rendered;
        if (opts->device.gpu()) {
            std::optional<RenderResult> r =
                render_on_gpu(*scene, built.accel, settings, opts->device);
            if (!r) {
                result.exit_code = kExitFailure;
                return;
            }
            rendered = std::move(*r);
        } else {
            ProgressBar bar("render");
            rendered = render(*scene, built.accel, settings, bar.job());
        }
        if (interrupted()) {
            result.exit_code = kExitInterrupted;
            return;
        }
        note_stage("PNG writing");
        if (const std::string err = write_png(opts->out, rendered.image, interrupt_token());
            !err.empty()) {
            if (interrupted()) {
                result.exit_code = kExitInterrupted;
                return;
            }
            std::cerr << err << "\n";
            result.exit_code = kExitFailure;
            return;
        }
        print_render_report(*opts, *scene, rendered, structure_label(params, built.accel),
                            built.seconds);
        result.exit_code = kExitOk;
    });
}

}  // namespace accelscope
