// `accelscope build [SCENE] [build options] [--structure bvh|kdtree|grid] [--threads N]
// [--json OUT]`: builds one structure and prints its statistics (core compute_stats for a BVH, the
// same numbers the GUI's statistics panel shows; compute_accel_stats for the others, with the same
// JSON keys plus the kind's own figures).
#include <cstdio>
#include <memory>

#include "app/cli/cli_common.h"
#include "app/cli/cli_structure.h"
#include "app/cli/commands.h"
#include "core/accel/structure_kinds.h"
#include "core/bvh/build/build.h"
#include "core/bvh/build/bvh_param_table.h"
#include "core/bvh/stats/bvh_stats.h"

namespace accelscope {

namespace {

struct BuildCommandOptions {
    std::string scene;
    BuildOptions build;
    StructureOptions structure;
    unsigned threads = 0;
    std::string json_out;
};

// A kd-tree or grid: the figures every kind has, named as its kind row names them, then the
// kind's own fields.
int build_other_structure(const BuildCommandOptions& o, const Scene& scene,
                          const AccelBuildParams& p) {
    const TimedAccel built = build_accel_with_progress(scene, p);
    if (interrupted()) return kExitInterrupted;  // run_cli says so
    const AccelStats s = compute_accel_stats(built.accel, cost_of(p));
    const StructureKindRow& k = kind_row(p.kind);
    std::printf("scene              %s\n", scene_display_name(o.scene).c_str());
    std::printf("triangles          %zu\n", scene.size());
    std::printf("structure          %s\n", structure_label(p, built.accel).c_str());
    std::printf("threads            %u\n", effective_threads());
    std::printf("build time         %.4f s\n", built.seconds);
    std::printf("%-18s %llu  (%llu %s)\n", k.node_word, static_cast<unsigned long long>(s.nodes),
                static_cast<unsigned long long>(s.leaves), k.leaf_word);
    if (k.has_depth) std::printf("depth              max %u\n", s.depth_max);
    for (const StatField& f : s.fields) std::printf("%-18s %s\n", f.label, f.text().c_str());
    std::printf("%-18s %.4f\n", k.cost_word, s.cost);
    std::printf("memory             %llu bytes\n", static_cast<unsigned long long>(s.memory_bytes));
    std::printf("peak RSS           %.1f MiB\n", double(peak_rss_bytes()) / (1024.0 * 1024.0));
    if (o.json_out.empty()) return kExitOk;
    nlohmann::json j = accel_stats_to_json(s);
    j["scene"] = scene_display_name(o.scene);
    j["triangles"] = scene.size();
    j["structure"] = structure_name(p.kind);
    j["params"] = accel_params_to_json(p);
    j["threads"] = effective_threads();
    j["build_seconds"] = built.seconds;
    j["peak_rss_bytes"] = peak_rss_bytes();
    return write_json_file(o.json_out, j) ? kExitOk : kExitFailure;
}

double bytes_per_triangle(const BvhStats& s, size_t triangles) {
    return triangles ? double(s.memory_bytes) / double(triangles) : 0.0;
}

void print_build_report(const std::string& spec, const Scene& scene, const BvhBuildParams& p,
                        const BvhStats& s, double build_seconds) {
    std::printf("scene              %s\n", scene_display_name(spec).c_str());
    std::printf("triangles          %zu\n", scene.size());
    std::printf("builder            %s  (%s)\n", builder_name(p.builder),
                parameter_summary(p).c_str());
    std::printf("threads            %u\n", effective_threads());
    std::printf("build time         %.4f s\n", build_seconds);
    std::printf("nodes              %llu  (%llu inner, %llu leaves)\n",
                static_cast<unsigned long long>(s.nodes), static_cast<unsigned long long>(s.inner),
                static_cast<unsigned long long>(s.leaves));
    std::printf("depth              max %u, mean leaf depth %.2f\n", s.depth_max, s.depth_avg);
    std::printf("SAH cost           %.4f\n", s.sah_cost);
    std::printf("memory             %llu bytes (%.2f bytes/triangle)\n",
                static_cast<unsigned long long>(s.memory_bytes),
                bytes_per_triangle(s, scene.size()));
    std::printf("leaf sizes        ");
    for (size_t k = 0; k < s.leaf_size_hist.size(); ++k)
        if (s.leaf_size_hist[k])
            std::printf(" %zu:%llu", k, static_cast<unsigned long long>(s.leaf_size_hist[k]));
    std::printf("\n");
    std::printf("peak RSS           %.1f MiB\n", double(peak_rss_bytes()) / (1024.0 * 1024.0));
}

void print_insertion_report(const BvhBuildParams& p, const BvhBuildLog& log) {
    if (p.builder == BvhBuilder::Incremental) {
        std::printf("insertions         %llu in %.4f s (%.0f triangles/s), %llu conflicts\n",
                    static_cast<unsigned long long>(log.insertions), log.initial_seconds,
                    log.initial_seconds > 0 ? double(log.insertions) / log.initial_seconds : 0.0,
                    static_cast<unsigned long long>(log.conflicts));
        std::printf("global updates     %u in %.4f s\n", log.updates, log.optimise_seconds);
    } else {
        std::printf("initial build      %s, %.4f s, cost %.4f (one triangle per leaf)\n",
                    builder_name(p.insertion_from), log.initial_seconds, log.initial_cost);
        std::printf("optimisation       %.4f s%s\n", log.optimise_seconds,
                    log.reverted ? " (reverted: ended above the start)" : "");
    }
    if (!log.passes.empty())
        std::printf("passes             %zu, cost %.4f -> %.4f (one triangle per leaf)\n",
                    log.passes.size(), log.passes.front().cost_before,
                    log.passes.back().cost_after);
}

nlohmann::json insertion_log_json(const BvhBuildLog& log) {
    nlohmann::json passes = nlohmann::json::array();
    for (const InsertionPassLog& pl : log.passes)
        passes.push_back({{"pass", pl.pass},
                          {"cost_before", pl.cost_before},
                          {"cost_after", pl.cost_after},
                          {"nodes_updated", pl.nodes_updated},
                          {"seconds", pl.seconds}});
    return {{"initial_seconds", log.initial_seconds},
            {"initial_cost", log.initial_cost},
            {"optimise_seconds", log.optimise_seconds},
            {"insertions", log.insertions},
            {"conflicts", log.conflicts},
            {"updates", log.updates},
            {"reverted", log.reverted},
            {"passes", passes}};
}

}  // namespace

void add_build_command(CLI::App& app, CommandResult& result) {
    auto opts = std::make_shared<BuildCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "build", "build a BVH, kd-tree or grid over a scene and print its statistics");
    add_scene_argument(*cmd, opts->scene);
    add_build_options(*cmd, opts->build);
    add_structure_options(*cmd, opts->structure, false);
    add_threads_option(*cmd, opts->threads);
    cmd->add_option("--json", opts->json_out, "also write the statistics as JSON to this file");
    cmd->callback([opts, &result] {
        AccelBuildParams accel;
        int rc = resolve_build_options(opts->build);
        if (rc == kExitOk) rc = resolve_structure_options(opts->structure, opts->build, accel);
        if (rc != kExitOk) {
            result.exit_code = rc;
            return;
        }
        const ThreadLimit limit(opts->threads);
        const auto scene = load_scene_or_report(opts->scene);
        if (!scene) {
            result.exit_code = kExitFailure;
            return;
        }
        if (const int fits = check_build_memory_or_report(*scene, accel)) {
            result.exit_code = fits;
            return;
        }
        if (accel.kind != StructureKind::Bvh) {
            result.exit_code = build_other_structure(*opts, *scene, accel);
            return;
        }
        const BvhBuildParams& p = opts->build.params;
        BvhBuildLog log;
        const TimedBvh built = build_bvh_with_progress(*scene, p, &log);
        if (interrupted()) {
            result.exit_code = kExitInterrupted;  // run_cli says so
            return;
        }
        const BvhStats s = compute_stats(built.bvh, p.cost);
        print_build_report(opts->scene, *scene, p, s, built.seconds);
        const bool insertion =
            p.builder == BvhBuilder::InsertionOpt || p.builder == BvhBuilder::Incremental;
        if (insertion) print_insertion_report(p, log);
        const bool gpu = builder_row(tree_builder(p)).gpu;
        const double mtri =
            log.gpu_seconds > 0.0 ? double(scene->size()) / log.gpu_seconds * 1e-6 : 0.0;
        if (gpu)
            std::printf(
                "gpu passes         %.4f s (%.3g Mtri/s; %s), %u dispatches; upload %.4f s, "
                "download %.4f s\n",
                log.gpu_seconds, mtri, log.gpu_timer_used ? "timer queries" : "to glFinish",
                log.gpu_dispatches, log.gpu_upload_seconds, log.gpu_download_seconds);
        if (gpu && log.gpu_pool_tasks > 0)
            std::printf("task pool          %u task records over %u worker dispatches\n",
                        log.gpu_pool_tasks, log.gpu_pool_rounds);
        if (!opts->json_out.empty()) {
            nlohmann::json j = {
                {"scene", scene_display_name(opts->scene)},
                {"triangles", scene->size()},
                {"builder", builder_name(p.builder)},
                {"params", params_to_json(p)},
                {"threads", effective_threads()},
                {"nodes", s.nodes},
                {"inner", s.inner},
                {"leaves", s.leaves},
                {"depth_max", s.depth_max},
                {"depth_avg", s.depth_avg},
                {"leaf_size_hist", s.leaf_size_hist},
                {"sah_cost", s.sah_cost},
                {"memory_bytes", s.memory_bytes},
                {"bytes_per_triangle", bytes_per_triangle(s, scene->size())},
                {"build_seconds", built.seconds},
                // ru_maxrss covers the whole process: scene loading and the build together.
                {"peak_rss_bytes", peak_rss_bytes()},
            };
            if (insertion) j["insertion_log"] = insertion_log_json(log);
            if (gpu)
                j["gpu"] = {{"seconds", log.gpu_seconds},
                            {"mtri_per_s", mtri},
                            {"timed_by", log.gpu_timer_used ? "timer_query" : "glfinish"},
                            {"dispatches", log.gpu_dispatches},
                            {"upload_seconds", log.gpu_upload_seconds},
                            {"download_seconds", log.gpu_download_seconds},
                            {"pool_tasks", log.gpu_pool_tasks},
                            {"pool_rounds", log.gpu_pool_rounds}};
            if (!write_json_file(opts->json_out, j)) {
                result.exit_code = kExitFailure;
                return;
            }
        }
        result.exit_code = kExitOk;
    });
}

}  // namespace accelscope
