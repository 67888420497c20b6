// `accelscope bench [SCENE] [build options] [--structure KIND] [--traversal NAME] [--isa ISA]
//  [--camera EYE,TARGET[,FOVY]] [--rays primary|diffuse] [--width W --height H] [--threads N]
//  [--repeat R] [--reference embree] [--packets] [--device cpu|gpu] [--json OUT]`
//
// Traces one batch of rays (the benchmark camera's primary rays, or one diffuse bounce from their
// hits) through the chosen structure and optionally through Embree, under the same scheduling: a
// warm-up pass, then the best of R timed passes. Before anything is compared the two are checked
// against each other ray by ray (agreement), as tinybvh's speed test does. `--traversal dacrt
// --device gpu`: the rays by divide-and-conquer ray tracing on the GPU (no structure traversed),
// against the CPU's default traversal of the structure and the structure's GPU kernel.
#include <tbb/combinable.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>

#include "app/cli/cli_common.h"
#include "app/cli/cli_gpu.h"
#include "app/cli/cli_ray_options.h"
#include "app/cli/cli_structure.h"
#include "app/cli/commands.h"
#include "app/cli/embree_reference.h"
#include "app/cli/ray_chunks.h"
#include "core/accel/structure_kinds.h"
#include "core/bvh/build/bvh_param_table.h"
#include "core/render/camera.h"
#include "core/render/ray_gen.h"

namespace accelscope {

namespace {

struct BenchOptions {
    std::string scene;
    BuildOptions build;
    StructureOptions structure;
    RayOptions ray;
    std::string rays_kind = "primary";
    uint32_t width = 1280, height = 800;
    unsigned threads = 0;
    uint32_t repeat = 5;
    std::string reference;  // "" or "embree"
    bool packets = false;
    DeviceOptions device;
    std::string json_out;
};

// The statistics of one traced batch that the report compares between tracers.
struct TraceSummary {
    double seconds_best = 0.0;
    double mrays_per_s = 0.0;
    uint64_t hits = 0;
    double checksum_t = 0.0;
};

// One untimed warm-up (caches, page faults, thread pool start-up), then the best of `repeat`.
// The hits of the last pass are left in `hits` for the checksum and the agreement check.
TraceSummary time_trace(const std::function<void(std::vector<Hit>&)>& trace, size_t rays,
                        uint32_t repeat, std::vector<Hit>& hits) {
    trace(hits);
    TraceSummary s;
    s.seconds_best = std::numeric_limits<double>::infinity();
    for (uint32_t i = 0; i < repeat && !interrupted(); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        trace(hits);
        s.seconds_best = std::min(s.seconds_best, seconds_since(t0));
    }
    s.mrays_per_s = s.seconds_best > 0.0 ? double(rays) / s.seconds_best * 1e-6 : 0.0;
    // Sequential and in ray order, so the checksum does not depend on the thread count.
    for (const Hit& h : hits) {
        if (!h.valid()) continue;
        ++s.hits;
        s.checksum_t += double(h.t);
    }
    return s;
}

void trace_ours(Traversal traversal, const Accel& accel, const Scene& scene,
                const std::vector<Ray>& rays, std::vector<Hit>& hits) {
    hits.assign(rays.size(), Hit{});
    const Triangle* tris = scene.triangles.data();
    for_each_ray_chunk(
        rays.size(),
        [&](size_t begin, size_t end) {
            intersect_closest_batch(accel, traversal, tris, rays.data() + begin,
                                    hits.data() + begin, end - begin);
        },
        interrupt_token());
}

// The extra, untimed pass with CountingObserver, through the same traversal as the timed passes:
// per-ray work the timing alone cannot show.
// `per_ray` (when given): each ray's box and primitive tests, the CPU side of --device gpu's
// count check, from the same pass.
struct RayCounts {
    std::vector<uint32_t> box, prim;
};

CountingObserver count_work(Traversal traversal, const Accel& accel, const Scene& scene,
                            const std::vector<Ray>& rays, RayCounts* per_ray = nullptr) {
    if (per_ray) {
        per_ray->box.assign(rays.size(), 0);
        per_ray->prim.assign(rays.size(), 0);
    }
    tbb::combinable<CountingObserver> per_thread;
    const Triangle* tris = scene.triangles.data();
    for_each_ray_chunk(
        rays.size(),
        [&](size_t begin, size_t end) {
            CountingObserver& obs = per_thread.local();
            for (size_t i = begin; i < end; ++i) {
                Hit h;
                const uint64_t box0 = obs.box_tests, prim0 = obs.prim_tests;
                intersect_closest(accel, traversal, tris, rays[i], h, obs);
                if (per_ray) {
                    per_ray->box[i] = uint32_t(obs.box_tests - box0);
                    per_ray->prim[i] = uint32_t(obs.prim_tests - prim0);
                }
            }
        },
        interrupt_token());
    CountingObserver total;
    per_thread.combine_each([&](const CountingObserver& c) {
        total.box_tests += c.box_tests;
        total.prim_tests += c.prim_tests;
        total.steps += c.steps;
        total.leaves += c.leaves;
    });
    return total;
}

// Fraction of rays whose nearest hit is the same triangle in both, or that both miss.
double agreement(const std::vector<Hit>& a, const std::vector<Hit>& b) {
    if (a.empty()) return 1.0;
    uint64_t same = 0;
    for (size_t i = 0; i < a.size(); ++i) same += a[i].prim == b[i].prim;
    return double(same) / double(a.size());
}

nlohmann::json summary_to_json(const TraceSummary& s) {
    return {{"mrays_per_s", s.mrays_per_s},
            {"seconds_best", s.seconds_best},
            {"hits", s.hits},
            {"checksum_t", s.checksum_t}};
}

// build_seconds < 0: the row shares the build of the row above (Embree's packet tracer).
void print_row(const char* name, const TraceSummary& s, double build_seconds) {
    std::printf("%-18s %10.3f %12.6f %10llu %20.6f", name, s.mrays_per_s, s.seconds_best,
                static_cast<unsigned long long>(s.hits), s.checksum_t);
    if (build_seconds >= 0.0)
        std::printf(" %10.4f\n", build_seconds);
    else
        std::printf(" %10s\n", "-");
}

int run_bench(const BenchOptions& o) {
    BenchOptions opts = o;
    AccelBuildParams params;
    Traversal traversal = Traversal::Stack;
    if (const int rc = take_dacrt_traversal(opts.structure, opts.device)) return rc;
    if (const int rc =
            resolve_tracing_options(opts.build, opts.structure, opts.ray, params, traversal))
        return rc;
    const bool gpu = opts.device.gpu();
    if (gpu) {
        if (const std::string err = opts.device.check(params.kind, traversal); !err.empty()) {
            std::cerr << err << "\n";
            return kExitUsage;
        }
        if (opts.device.schedule == "tiles" && opts.rays_kind != "primary") {
            std::cerr << "--gpu-schedule tiles: the rays must be an image (--rays primary); "
                         "diffuse rays start only where primary rays hit\n";
            return kExitUsage;
        }
    }
    if (!opts.reference.empty() && !embree_available()) {
        std::cerr << "Embree reference is not available in this build\n";
        return kExitUsage;
    }
    const ThreadLimit limit(opts.threads);
    int loaded = kExitOk;
    const auto scene = load_traceable_scene_or_report(opts.scene, params, loaded);
    if (!scene) return loaded;
    const BvhBuildParams& p = opts.build.params;
    const TimedAccel built = build_accel_with_progress(*scene, params);
    if (interrupted()) return kExitInterrupted;  // run_cli says so
    const AccelStats stats = compute_accel_stats(built.accel, cost_of(params));

    const std::optional<Camera> camera = camera_or_report(opts.ray, scene->bounds);
    if (!camera) return kExitUsage;
    std::vector<Ray> rays = make_primary_rays(*camera, opts.width, opts.height);
    if (opts.rays_kind == "diffuse") {
        rays = make_diffuse_rays(*scene, built.accel, rays);
        if (rays.empty())
            std::cerr << "warning: no primary ray hits the scene, so there are no diffuse rays\n";
    }
    const size_t n = rays.size();

    note_stage("tracing");
    std::vector<Hit> ours_hits;
    const TraceSummary ours = time_trace(
        [&](std::vector<Hit>& h) { trace_ours(traversal, built.accel, *scene, rays, h); }, n,
        opts.repeat, ours_hits);
    RayCounts cpu_counts;
    const CountingObserver work =
        count_work(traversal, built.accel, *scene, rays, gpu ? &cpu_counts : nullptr);
    if (interrupted()) return kExitInterrupted;  // run_cli says so
    const double per_ray = n ? 1.0 / double(n) : 0.0;

    std::printf("scene              %s\n", scene_display_name(opts.scene).c_str());
    std::printf("triangles          %zu\n", scene->size());
    std::printf("structure          %s\n", structure_label(params, built.accel).c_str());
    if (built_by_bvh_builder(params.kind))
        std::printf("builder            %s  (%s)\n", builder_name(p.builder),
                    parameter_summary(p).c_str());
    std::printf("structure cost     %.4f, %llu nodes, %.2f MiB\n", stats.cost,
                static_cast<unsigned long long>(stats.nodes),
                double(stats.memory_bytes) / (1024.0 * 1024.0));
    std::printf("traversal          %s, kernel %s\n", traversal_name(traversal),
                traversal_kernel(traversal).c_str());
    std::printf("camera             %s\n",
                opts.ray.camera.empty() ? "benchmark" : opts.ray.camera.c_str());
    std::printf("rays               %zu %s (%ux%u)\n", n, opts.rays_kind.c_str(), opts.width,
                opts.height);
    std::printf("threads            %u, best of %u after one warm-up\n", effective_threads(),
                opts.repeat);
    std::printf("per ray            %.2f box tests, %.2f triangle tests, %.2f steps\n",
                double(work.box_tests) * per_ray, double(work.prim_tests) * per_ray,
                double(work.steps) * per_ray);
    std::printf("\n%-18s %10s %12s %10s %20s %10s\n", "tracer", "Mrays/s", "best s", "hits",
                "checksum_t", "build s");
    print_row(gpu ? "accelscope cpu" : "accelscope", ours, built.seconds);

    nlohmann::json j = {
        {"scene", scene_display_name(opts.scene)},
        {"triangles", scene->size()},
        {"structure", structure_name(params.kind)},
        {"builder", built_by_bvh_builder(params.kind) ? nlohmann::json(builder_name(p.builder))
                                                      : nlohmann::json()},
        {"params", accel_params_to_json(params)},
        {"stats", accel_stats_to_json(stats)},
        {"traversal", traversal_name(traversal)},
        {"kernel", traversal_kernel(traversal)},
        {"camera", opts.ray.camera.empty() ? "benchmark" : opts.ray.camera},
        {"rays_kind", opts.rays_kind},
        {"rays", n},
        {"width", opts.width},
        {"height", opts.height},
        {"threads", effective_threads()},
        {"repeat", opts.repeat},
        {"mrays_per_s", ours.mrays_per_s},
        {"seconds_best", ours.seconds_best},
        {"hits", ours.hits},
        {"checksum_t", ours.checksum_t},
        {"box_tests_per_ray", double(work.box_tests) * per_ray},
        {"prim_tests_per_ray", double(work.prim_tests) * per_ray},
        {"steps_per_ray", double(work.steps) * per_ray},
        {"build_seconds", built.seconds},
    };

    // --device gpu: the same rays through the GPU kernel of the same traversal; its figures
    // become the run's (the CPU's go under "cpu"), checked against the CPU ray by ray.
    const std::vector<Hit>* compared = &ours_hits;
    std::vector<Hit> gpu_hits;
    double compared_mrays = ours.mrays_per_s;
    if (gpu) {
        note_stage("GPU tracing");
        std::optional<GpuSession> session =
            open_gpu_or_report(*scene, built.accel, opts.device.dacrt);
        if (!session) return kExitFailure;
        // One untimed warm-up, then the best of --repeat, as the CPU's rows.
        const auto time_gpu = [&](const GpuTraceRequest& request, GpuTraceResult& out,
                                  double& best_gpu, double& best_wall) {
            best_gpu = best_wall = std::numeric_limits<double>::infinity();
            for (uint32_t i = 0; i <= opts.repeat && !interrupted(); ++i) {
                if (const std::string err = session->tracer->trace(rays, request, out);
                    !err.empty()) {
                    std::cerr << "--device gpu: " << err << "\n";
                    return false;
                }
                if (i == 0) continue;
                best_gpu = std::min(best_gpu, out.gpu_seconds());
                best_wall = std::min(best_wall, out.wall_seconds);
            }
            return true;
        };
        GpuTraceResult out;
        GpuTraceRequest request = opts.device.request(traversal, opts.width);
        request.dacrt_counts = false;  // DACRT: the totals only, no per-ray atomics timed
        double best_gpu = 0.0, best_wall = 0.0;
        if (!time_gpu(request, out, best_gpu, best_wall)) return kExitFailure;
        if (interrupted()) return kExitInterrupted;
        gpu_hits = std::move(out.hits);
        TraceSummary g;
        g.seconds_best = best_gpu;
        g.mrays_per_s = best_gpu > 0.0 ? double(n) / best_gpu * 1e-6 : 0.0;
        for (const Hit& h : gpu_hits)
            if (h.valid()) ++g.hits, g.checksum_t += double(h.t);
        const double agree = agreement(ours_hits, gpu_hits);
        uint64_t counts_equal = 0, gpu_box = 0, gpu_prim = 0;
        if (opts.device.dacrt) {
            gpu_box = out.dacrt.box_tests;
            gpu_prim = out.dacrt.prim_tests;
        } else {
            for (size_t i = 0; i < n; ++i)
                gpu_box += out.box_tests[i], gpu_prim += out.prim_tests[i];
            // Counts of the GPU pass against the CPU counting pass of the same traversal.
            for (size_t i = 0; i < n; ++i)
                counts_equal += out.box_tests[i] == cpu_counts.box[i] &&
                                out.prim_tests[i] == cpu_counts.prim[i];
        }
        print_row(opts.device.dacrt ? "gpu dacrt" : "accelscope gpu", g, -1.0);
        // DACRT against the structure's GPU kernel on the same rays, where it has one.
        TraceSummary kernel;
        const bool with_kernel =
            opts.device.dacrt && check_gpu_traversal(params.kind, traversal).empty();
        if (with_kernel) {
            GpuTraceResult k;
            GpuTraceRequest kernel_request = opts.device.request(traversal, opts.width);
            kernel_request.method = GpuMethod::Traversal;
            double kernel_wall = 0.0;
            if (!time_gpu(kernel_request, k, kernel.seconds_best, kernel_wall)) return kExitFailure;
            kernel.mrays_per_s = double(n) / kernel.seconds_best * 1e-6;
            for (const Hit& h : k.hits)
                if (h.valid()) ++kernel.hits, kernel.checksum_t += double(h.t);
            print_row((std::string("gpu ") + traversal_name(traversal)).c_str(), kernel, -1.0);
        }
        std::printf(
            "gpu                %s, upload %.4f s, timed by %s; wall %.3f Mrays/s "
            "(rays up, results down)\n",
            session->renderer.c_str(), session->upload_seconds,
            out.timer_used ? "GL timer queries" : "glFinish (no timer for compute)",
            best_wall > 0.0 ? double(n) / best_wall * 1e-6 : 0.0);
        if (opts.device.dacrt) {
            const GpuDacrtReport& d = out.dacrt;
            std::printf(
                "gpu agreement      %.6f with the cpu (same nearest triangle, or both miss)\n",
                agree);
            std::printf("gpu per ray        %.2f cell tests, %.2f triangle tests (dacrt)\n",
                        double(gpu_box) * per_ray, double(gpu_prim) * per_ray);
            std::printf(
                "dacrt              %u batches of up to %u rays, %u cells (task records), %u "
                "dispatch rounds, %u redone; %.1f M id slots at most\n",
                d.batches, d.batch_rays, d.tasks, d.rounds, d.grows, double(d.id_slots) * 1e-6);
            if (with_kernel)
                std::printf("dacrt / kernel     %.3f (dacrt Mrays/s / gpu %s Mrays/s)\n",
                            g.mrays_per_s / kernel.mrays_per_s, traversal_name(traversal));
            j["gpu_method"] = "dacrt";
            j["dacrt"] = {{"batches", d.batches},     {"batch_rays", d.batch_rays},
                          {"tasks", d.tasks},         {"rounds", d.rounds},
                          {"grows", d.grows},         {"id_slots", d.id_slots},
                          {"box_tests", d.box_tests}, {"prim_tests", d.prim_tests}};
            if (with_kernel) {
                j["gpu_kernel"] = summary_to_json(kernel);
                j["gpu_kernel"]["traversal"] = traversal_name(traversal);
                j["dacrt_over_kernel"] = g.mrays_per_s / kernel.mrays_per_s;
            }
        } else {
            std::printf(
                "gpu agreement      %.6f with the cpu (same nearest triangle, or both miss), "
                "counts equal on %.6f\n",
                agree, n ? double(counts_equal) / double(n) : 1.0);
            std::printf("gpu per ray        %.2f box tests, %.2f triangle tests; schedule %s\n",
                        double(gpu_box) * per_ray, double(gpu_prim) * per_ray,
                        opts.device.schedule.c_str());
            j["gpu_method"] = "traversal";
        }
        if (out.persistent_rounds > 1)
            std::printf(
                "gpu pool           %u dispatch rounds (the rest after llvmpipe's loop "
                "budget ended invocations)\n",
                out.persistent_rounds);
        j["cpu"] = summary_to_json(ours);
        j["device"] = "gpu";
        j["gpu_renderer"] = session->renderer;
        j["gpu_schedule"] = opts.device.schedule;
        if (opts.device.schedule == "persistent") {
            j["gpu_workers"] =
                opts.device.workers ? opts.device.workers : GpuTracer::kPersistentGroups;
            j["gpu_persistent_rounds"] = out.persistent_rounds;
        }
        j["upload_seconds"] = session->upload_seconds;
        j["gpu_timed_by"] = out.timer_used ? "timer_query" : "glfinish";
        j["mrays_per_s"] = g.mrays_per_s;
        j["mrays_per_s_wall"] = best_wall > 0.0 ? double(n) / best_wall * 1e-6 : 0.0;
        j["seconds_best"] = g.seconds_best;
        j["hits"] = g.hits;
        j["checksum_t"] = g.checksum_t;
        j["agreement_cpu"] = agree;
        if (!opts.device.dacrt)
            j["counts_agreement_cpu"] = n ? double(counts_equal) / double(n) : 1.0;
        j["gpu_box_tests_per_ray"] = double(gpu_box) * per_ray;
        j["gpu_prim_tests_per_ray"] = double(gpu_prim) * per_ray;
        compared = &gpu_hits;
        compared_mrays = g.mrays_per_s;
    } else {
        j["device"] = "cpu";
    }

    if (opts.reference == "embree") {
        std::string error;
        const auto ref = EmbreeReference::create(*scene, error);
        if (!ref) {
            std::cerr << error << "\n";
            return kExitFailure;
        }
        std::vector<Hit> ref_hits;
        const TraceSummary single =
            time_trace([&](std::vector<Hit>& h) { ref->trace(rays, h); }, n, opts.repeat, ref_hits);
        const double agree = agreement(*compared, ref_hits);
        const double ratio = single.mrays_per_s > 0.0 ? compared_mrays / single.mrays_per_s : 0.0;
        nlohmann::json r = summary_to_json(single);
        r["name"] = "embree";
        r["build_seconds"] = ref->build_seconds();
        print_row("embree", single, ref->build_seconds());
        if (opts.packets) {
            if (EmbreeReference::packets8_supported()) {
                std::vector<Hit> packet_hits;
                const TraceSummary packet8 =
                    time_trace([&](std::vector<Hit>& h) { ref->trace_packets8(rays, h); }, n,
                               opts.repeat, packet_hits);
                r["mrays_per_s_packet8"] = packet8.mrays_per_s;
                r["seconds_best_packet8"] = packet8.seconds_best;
                r["agreement_packet8"] = agreement(*compared, packet_hits);
                print_row("embree packet8", packet8, -1.0);
            } else {
                std::printf("embree packet8     skipped: this CPU has no AVX2\n");
            }
        }
        j["reference"] = r;
        j["agreement"] = agree;
        j["ratio"] = ratio;
        std::printf("\nagreement          %.6f (same nearest triangle, or both miss)\n", agree);
        std::printf("ratio              %.3f (accelscope%s / embree single-ray Mrays/s)\n", ratio,
                    gpu ? " gpu" : "");
    }

    if (!opts.json_out.empty() && !write_json_file(opts.json_out, j)) return kExitFailure;
    return kExitOk;
}

}  // namespace

void add_bench_command(CLI::App& app, CommandResult& result) {
    auto opts = std::make_shared<BenchOptions>();
    CLI::App* cmd = app.add_subcommand(
        "bench", "time closest-hit tracing of a ray batch (optionally against Embree)");
    add_scene_argument(*cmd, opts->scene);
    add_build_options(*cmd, opts->build);
    add_structure_options(*cmd, opts->structure, true);
    add_ray_options(*cmd, opts->ray);
    cmd->add_option("--rays", opts->rays_kind,
                    "primary: the benchmark camera's rays; diffuse: one cosine bounce from their "
                    "hits")
        ->check(CLI::IsMember({"primary", "diffuse"}))
        ->capture_default_str();
    cmd->add_option("--width", opts->width, "image width in rays")
        ->check(CLI::Range(1u, 16384u))
        ->capture_default_str();
    cmd->add_option("--height", opts->height, "image height in rays")
        ->check(CLI::Range(1u, 16384u))
        ->capture_default_str();
    add_threads_option(*cmd, opts->threads);
    cmd->add_option("--repeat", opts->repeat, "timed passes after the warm-up; the best counts")
        ->check(CLI::Range(1u, 1000u))
        ->capture_default_str();
    CLI::Option* reference =
        cmd->add_option("--reference", opts->reference, "also trace the rays with: embree")
            ->check(CLI::IsMember({"embree"}));
    cmd->add_flag("--packets", opts->packets,
                  "with --reference embree: also time rtcIntersect8 (needs AVX2)")
        ->needs(reference);
    add_device_options(*cmd, opts->device);
    cmd->add_option("--json", opts->json_out, "also write the results as JSON to this file");
    cmd->callback([opts, &result] { result.exit_code = run_bench(*opts); });
}

}  // namespace accelscope
