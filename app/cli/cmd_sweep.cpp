// accelscope sweep [SCENE] --structure KIND [build options] --param NAME=LO:HI:STEPS[:log]
//   [--param ...] [--kinds KIND,KIND,...] [--rays primary|diffuse|shadow|random] [--camera ...]
//   [--width W --height H] [--repeat N] [--threads N] [--no-epo] [--device cpu|gpu]
//   [--json OUT] [--csv OUT]
// The cost lab without a window (issue 17, core/cost/sweep.h): one or two parameters varied,
// every setting built, predicted (SAH, EPO) and measured (tests, steps, leaf count variability,
// time per ray on one thread, and with --device gpu on the GPU tracer); prints each setting, the
// best one and its speed-up over the defaults, and how well each predictor correlates with the
// measured time. --kinds sweeps several kinds in one run (a parameter goes to every kind that
// uses it, "KIND.NAME=..." to one) and compares them.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/cli_common.h"
#include "app/cli/cli_gpu.h"
#include "app/cli/cli_ray_options.h"
#include "app/cli/cli_structure.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/sweep_report.h"
#include "core/accel/structure_kinds.h"
#include "core/cost/sweep.h"
#include "render/gpu_batch_timing.h"

namespace accelscope {

namespace {

struct SweepOptions {
    std::string scene;
    BuildOptions build;
    StructureOptions structure;
    RayOptions ray;
    std::vector<std::string> params;
    std::string rays = "primary";
    uint32_t width = 320, height = 200;
    uint32_t repeat = 5;
    unsigned threads = 0;
    bool no_epo = false;
    float eval_kt = 1.0f, eval_ki = 1.0f;
    std::string json_out, csv_out;
    std::vector<std::string> kinds;  // --kinds: a sweep across these (default: --structure)
    DeviceOptions device;
};

std::string text_of(const std::optional<double>& v, const char* format = "%.3f") {
    if (!v) return "-";
    char b[32];
    std::snprintf(b, sizeof b, format, *v);
    return b;
}

std::string text_of_value(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

// The table's columns: the kind (across kinds), the swept values ("name=value"), the figures.
void print_header(bool across, bool gpu) {
    if (across) std::printf("%-7s ", "kind");
    std::printf("%-26s %10s %10s %9s %9s %8s %8s %9s %9s", "setting", "sah", "epo", "box/ray",
                "prim/ray", "steps", "lcv", "ns/ray", "Mrays/s");
    if (gpu) std::printf(" %9s", "gpu ns");
    std::printf(" %8s\n", "build s");
}

void print_setting(const SweepSetting& s, const std::vector<SweepAxis>& axes, const char* kind,
                   const char* label, bool gpu) {
    if (kind) std::printf("%-7s ", kind);
    std::string what = label ? label : "";
    for (size_t a = 0; !label && a < s.values.size() && a < axes.size(); ++a)
        what += (a ? " " : "") + axes[a].name + "=" + text_of_value(s.values[a]);
    std::printf("%-26s ", what.c_str());
    if (!s.error.empty()) {
        std::printf("skipped: %s\n", s.error.c_str());
        return;
    }
    const MeasuredCost& m = s.measured;
    std::printf("%10.3f %10s %9.2f %9.2f %8.2f %8.2f %9.1f %9.3f", s.sah_cost,
                text_of(s.epo).c_str(), m.box_tests, m.prim_tests, m.steps, m.leaf_stddev,
                m.ns_per_ray(), m.mrays_per_s());
    if (gpu) std::printf(" %9s", text_of(s.gpu_ns_per_ray(), "%.1f").c_str());
    std::printf(" %8.3f", s.build_seconds);
    if (!s.gpu_error.empty()) std::printf("  gpu: %s", s.gpu_error.c_str());
    std::printf("\n");
    std::fflush(stdout);
}

void print_correlations(const char* label, const SweepCorrelations& c) {
    std::printf(
        "%-10s SAH pearson %s spearman %s; EPO %s %s; (1 - w) SAH + w EPO at w = %.2f: %s %s\n",
        label, text_of(c.sah.pearson).c_str(), text_of(c.sah.spearman).c_str(),
        text_of(c.epo.pearson).c_str(), text_of(c.epo.spearman).c_str(), c.combined_w,
        text_of(c.combined.pearson).c_str(), text_of(c.combined.spearman).c_str());
}

// Each kind of --kinds (default: --structure's) with its base parameters and traversal; the
// --traversal given must be one of every kind's.
int resolve_kinds(const SweepOptions& o, const AccelBuildParams& params, Traversal traversal,
                  std::vector<SweepRequest>& parts) {
    std::vector<std::string> kinds = o.kinds;
    if (kinds.empty()) kinds.push_back(structure_name(params.kind));
    for (const std::string& name : kinds) {
        SweepRequest rq;
        rq.base = params;
        rq.base.kind = parse_structure(name).value_or(params.kind);  // CLI11 checked the names
        rq.traversal = default_traversal(rq.base.kind);
        if (rq.base.kind == params.kind) {
            rq.traversal = traversal;
        } else if (!o.structure.traversal.empty()) {
            const std::optional<Traversal> t = parse_traversal(rq.base.kind, o.structure.traversal);
            if (!t) {
                std::cerr << "--traversal " << o.structure.traversal << ": " << name << " has "
                          << traversal_names(rq.base.kind) << "\n";
                return kExitUsage;
            }
            rq.traversal = *t;
        }
        for (const SweepRequest& p : parts)
            if (p.base.kind == rq.base.kind) {
                std::cerr << "--kinds: " << name << " is named twice\n";
                return kExitUsage;
            }
        if (std::string err = validate(rq.base); !err.empty()) {
            std::cerr << err << "\n";
            return kExitUsage;
        }
        parts.push_back(std::move(rq));
    }
    return kExitOk;
}

// Best over the kinds: the kind, the values and the speed-ups.
void print_best(const std::vector<SweepRequest>& parts, const SweepAcrossResult& r) {
    if (!r.best) {
        std::printf("best       none (no valid setting)\n");
        return;
    }
    const auto [p, i] = *r.best;
    const SweepResult& part = r.parts[p];
    const SweepSetting& b = part.settings[i];
    std::printf("best       ");
    if (parts.size() > 1) std::printf("%s: ", structure_name(parts[p].base.kind));
    for (size_t a = 0; a < parts[p].axes.size(); ++a)
        std::printf("%s = %g  ", parts[p].axes[a].name.c_str(), b.values[a]);
    const double ns = *setting_ns_per_ray(b, part.ranked_by);
    std::printf("%.1f ns/ray%s: %.3fx the defaults", ns,
                part.ranked_by == SweepClock::Gpu ? " on the gpu" : "", sweep_speedup(part));
    if (parts.size() > 1)
        std::printf(" of %s, %.3fx the fastest kind's defaults", structure_name(parts[p].base.kind),
                    sweep_across_speedup(r));
    std::printf("\n");
}

int run_sweep_command(const SweepOptions& o) {
    SweepOptions opts = o;
    AccelBuildParams params;
    Traversal traversal = Traversal::Stack;
    if (const int rc =
            resolve_tracing_options(opts.build, opts.structure, opts.ray, params, traversal))
        return rc;
    const std::optional<RayDistribution> dist = parse_ray_distribution(opts.rays);
    std::vector<SweepRequest> parts;
    if (const int rc = resolve_kinds(opts, params, traversal, parts)) return rc;
    std::vector<SweepParam> specs;
    for (const std::string& spec : opts.params) {
        std::string err;
        const std::optional<SweepParam> p = parse_sweep_param(spec, err);
        if (!p) {
            std::cerr << err << "\n";
            return kExitUsage;
        }
        specs.push_back(*p);
    }
    std::vector<AccelBuildParams> bases;
    for (const SweepRequest& rq : parts) bases.push_back(rq.base);
    std::vector<std::vector<SweepAxis>> axes;
    if (std::string err = resolve_sweep_kinds(bases, specs, axes); !err.empty()) {
        std::cerr << err << "\n";
        return kExitUsage;
    }
    const bool gpu = opts.device.gpu();
    if (gpu && opts.device.schedule == "tiles" && *dist != RayDistribution::Primary) {
        std::cerr << "--gpu-schedule tiles: the rays must be an image (--rays primary); "
                  << opts.rays << " rays are not\n";
        return kExitUsage;
    }
    for (SweepRequest& rq : parts)
        if (gpu && !gpu_kernel_for(rq.traversal)) {
            std::cerr << check_gpu_traversal(rq.base.kind, rq.traversal) << "\n";
            return kExitUsage;
        }
    const ThreadLimit limit(opts.threads);
    int loaded = kExitOk;
    const auto scene = load_traceable_scene_or_report(opts.scene, params, loaded);
    if (!scene) return loaded;
    for (const AccelBuildParams& b : bases)
        if (const int fits = check_build_memory_or_report(*scene, b)) return fits;
    const std::optional<Camera> camera = camera_or_report(opts.ray, scene->bounds);
    if (!camera) return kExitUsage;
    RayBatch batch;
    {
        // The rays do not depend on the setting: made once from a BVH of the scene.
        AccelBuildParams bvh;
        const Accel reference = build_accel(*scene, bvh);
        batch = make_ray_batch(*scene, reference, *dist, *camera, opts.width, opts.height);
    }
    if (batch.rays.empty()) {
        std::cerr << "--rays " << opts.rays << ": no rays (no primary ray hits the scene)\n";
        return kExitFailure;
    }
    const std::optional<GpuSession> session =
        gpu ? open_gpu_context_or_report() : std::optional<GpuSession>{};
    if (gpu && !session) return kExitFailure;
    for (size_t k = 0; k < parts.size(); ++k) {
        SweepRequest& rq = parts[k];
        rq.scene = &*scene;
        rq.axes = axes[k];
        rq.batch = batch;
        rq.repeat = opts.repeat;
        rq.epo = !opts.no_epo;
        rq.eval_cost = {opts.eval_kt, opts.eval_ki};
        if (!gpu) continue;
        rq.rank_by = SweepClock::Gpu;
        rq.gpu = [&session, &scene, &opts, t = rq.traversal](const Accel& accel, const RayBatch& b,
                                                             double& seconds) {
            GpuBatchTime out;
            std::string err = time_gpu_batch(*session->tracer, *scene, accel, t, b.rays, b.any_hit,
                                             opts.repeat, out, opts.device.request(t, opts.width));
            seconds = out.seconds;
            return err;
        };
    }
    const bool across = parts.size() > 1;
    std::string what;
    for (const SweepRequest& rq : parts)
        what += std::string(what.empty() ? "" : ", ") + structure_name(rq.base.kind) + " " +
                traversal_name(rq.traversal);
    std::printf("sweep      %s (%zu triangles), %s, %zu %s rays, time on 1 thread, best of %u\n",
                scene_display_name(opts.scene).c_str(), scene->size(), what.c_str(),
                batch.rays.size(), opts.rays.c_str(), opts.repeat);
    if (gpu)
        std::printf("gpu        %s, schedule %s: settings ranked by their gpu time\n",
                    session->renderer.c_str(), opts.device.schedule.c_str());
    std::printf("predicted  SAH and EPO with K_T = %g, K_I = %g (the same for every setting)\n",
                double(opts.eval_kt), double(opts.eval_ki));
    print_header(across, gpu);
    note_stage("sweep");
    JobControl job;
    job.stop = interrupt_token();
    const SweepAcrossResult r =
        run_sweep_across(parts, job, [&](size_t part, int index, const SweepSetting& s) {
            print_setting(s, parts[part].axes,
                          across ? structure_name(parts[part].base.kind) : nullptr,
                          index < 0 ? "defaults" : nullptr, gpu);
        });
    if (interrupted()) return report_interrupted("sweep");

    print_best(parts, r);
    for (size_t k = 0; k < r.parts.size(); ++k) {
        const std::string label =
            across ? std::string(structure_name(parts[k].base.kind)) : std::string("correlate");
        print_correlations(label.c_str(), r.parts[k].cpu);
        if (gpu) print_correlations((label + " gpu").c_str(), r.parts[k].gpu);
    }
    if (across) {
        print_correlations("all kinds", r.pooled_cpu);
        if (gpu) print_correlations("all gpu", r.pooled_gpu);
    }
    if (const std::string err =
            write_sweep_files(opts.json_out, opts.csv_out, parts, r, opts.scene);
        !err.empty()) {
        std::cerr << err << "\n";
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace

void add_sweep_command(CLI::App& app, CommandResult& result) {
    auto opts = std::make_shared<SweepOptions>();
    CLI::App* cmd = app.add_subcommand(
        "sweep",
        "vary one or two build parameters: build, predict (SAH, EPO) and measure each setting");
    add_scene_argument(*cmd, opts->scene);
    add_build_options(*cmd, opts->build);
    add_structure_options(*cmd, opts->structure, true);
    add_ray_options(*cmd, opts->ray);
    cmd->add_option("--param", opts->params,
                    "NAME=LO:HI:STEPS[:log]: a parameter of --structure's kind and its values "
                    "(one or two per kind; e.g. kt=0.5:4:8, max-leaf=1:16:16; with --kinds, "
                    "KIND.NAME=... sweeps one kind's, e.g. grid.lambda=1:8:8)")
        ->required()
        ->expected(1, 8);
    std::vector<std::string> kinds;
    for (StructureKind k : structure_kinds()) kinds.emplace_back(structure_name(k));
    cmd->add_option("--kinds", opts->kinds,
                    "sweep across these kinds (comma-separated, e.g. bvh,kdtree,grid): each "
                    "built with the --param rows it uses (a kind with none: its defaults) and "
                    "compared in one table; the --traversal given must be every kind's")
        ->delimiter(',')
        ->check(CLI::IsMember(kinds));
    add_device_options(*cmd, opts->device);
    cmd->add_option("--rays", opts->rays,
                    std::string("the ray batch: ") + ray_distribution_names() +
                        " (shadow: from the primary hits to a point light; random: lines "
                        "through the scene box)")
        ->check(CLI::IsMember({"primary", "diffuse", "shadow", "random"}))
        ->capture_default_str();
    cmd->add_option("--width", opts->width, "primary image width (random: width * height rays)")
        ->check(CLI::Range(1u, 4096u))
        ->capture_default_str();
    cmd->add_option("--height", opts->height, "primary image height")
        ->check(CLI::Range(1u, 4096u))
        ->capture_default_str();
    cmd->add_option("--repeat", opts->repeat, "timed passes per setting after a warm-up (best)")
        ->check(CLI::Range(1u, 100u))
        ->capture_default_str();
    add_threads_option(*cmd, opts->threads);
    cmd->add_flag("--no-epo", opts->no_epo, "skip EPO (its cost grows with the scene's overlap)");
    cmd->add_option("--eval-kt", opts->eval_kt,
                    "K_T that SAH and EPO are evaluated with for every setting")
        ->check(CLI::Range(0.0f, 1e6f))
        ->capture_default_str();
    cmd->add_option("--eval-ki", opts->eval_ki,
                    "K_I that SAH and EPO are evaluated with for every setting")
        ->check(CLI::Range(1e-6f, 1e6f))
        ->capture_default_str();
    cmd->add_option("--json", opts->json_out,
                    "write every setting, the best and the correlations (across kinds: one "
                    "object per kind under \"kinds\")");
    cmd->add_option("--csv", opts->csv_out, "write one row per setting");
    cmd->callback([opts, &result] { result.exit_code = run_sweep_command(*opts); });
}

}  // namespace accelscope
