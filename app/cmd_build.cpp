// `accelscope build [SCENE] [build options] [--threads N] [--json OUT]`: builds one BVH and
// prints its statistics (core compute_stats, the same numbers the GUI's statistics panel shows).
#include <cstdio>
#include <memory>

#include "app/cli_common.h"
#include "app/commands.h"
#include "core/bvh/bvh_stats.h"

namespace accelscope {

namespace {

struct BuildCommandOptions {
    std::string scene;
    BuildOptions build;
    unsigned threads = 0;
    std::string json_out;
};

double bytes_per_triangle(const BvhStats& s, size_t triangles) {
    return triangles ? double(s.memory_bytes) / double(triangles) : 0.0;
}

void print_build_report(const std::string& spec, const Scene& scene, const BvhBuildParams& p,
                        const BvhStats& s, double build_seconds) {
    std::printf("scene              %s\n", scene_display_name(spec).c_str());
    std::printf("triangles          %zu\n", scene.size());
    std::printf(
        "builder            %s  (kt %g, ki %g, max-leaf %u, min-leaf %u, bins %u, "
        "max-depth %u, %s)\n",
        builder_name(p.builder), p.cost.kt, p.cost.ki, p.max_leaf, p.min_leaf, p.bins, p.max_depth,
        p.parallel ? "parallel" : "sequential");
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

}  // namespace

void add_build_command(CLI::App& app, CommandResult& result) {
    auto opts = std::make_shared<BuildCommandOptions>();
    CLI::App* cmd =
        app.add_subcommand("build", "build a BVH over a scene and print its statistics");
    add_scene_argument(*cmd, opts->scene);
    add_build_options(*cmd, opts->build);
    add_threads_option(*cmd, opts->threads);
    cmd->add_option("--json", opts->json_out, "also write the statistics as JSON to this file");
    cmd->callback([opts, &result] {
        if (const int rc = resolve_build_options(opts->build)) {
            result.exit_code = rc;
            return;
        }
        const ThreadLimit limit(opts->threads);
        const auto scene = load_scene_or_report(opts->scene);
        if (!scene) {
            result.exit_code = kExitFailure;
            return;
        }
        const BvhBuildParams& p = opts->build.params;
        const TimedBvh built = build_bvh_with_progress(*scene, p);
        const BvhStats s = compute_stats(built.bvh, p.cost);
        print_build_report(opts->scene, *scene, p, s, built.seconds);
        if (!opts->json_out.empty()) {
            const nlohmann::json j = {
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
            if (!write_json_file(opts->json_out, j)) {
                result.exit_code = kExitFailure;
                return;
            }
        }
        result.exit_code = kExitOk;
    });
}

}  // namespace accelscope
