#include "app/cli/cli_structure.h"

#include <algorithm>
#include <iostream>

#include "app/cli/cli_params.h"
#include "core/accel/structure_kinds.h"

namespace accelscope {

void add_structure_options(CLI::App& cmd, StructureOptions& o, bool with_traversal) {
    std::vector<std::string> kinds;
    for (StructureKind k : structure_kinds()) kinds.emplace_back(structure_name(k));
    cmd.add_option("--structure", o.structure, "acceleration structure: " + structure_names())
        ->check(CLI::IsMember(kinds))
        ->capture_default_str();
    if (with_traversal) {
        std::vector<std::string> names;
        for (Traversal t : all_traversals())
            if (std::find(names.begin(), names.end(), traversal_name(t)) == names.end())
                names.emplace_back(traversal_name(t));
        names.emplace_back(kDacrtName);
        std::string help = "traversal (default: the structure's default):";
        for (StructureKind k : structure_kinds())
            help += std::string(" ") + structure_name(k) + ": " + traversal_names(k) +
                    " (default " + traversal_name(default_traversal(k)) + ");";
        help +=
            " any kind: dacrt (bench and render with --device gpu: divide-and-conquer ray "
            "tracing through the GPU task pool, no structure traversed)";
        cmd.add_option("--traversal", o.traversal, help)->check(CLI::IsMember(names));
    }
    // The other kinds' rows (the BVH's come from add_build_options).
    for (const StructureKindRow& k : structure_kind_rows()) {
        if (k.bvh_builder) continue;
        const StructureAdapter& a = k.adapter();
        add_param_options(cmd, a.param_sections(), a.settings(o.settings));
    }
}

int resolve_structure_options(const StructureOptions& o, const BuildOptions& bvh,
                              AccelBuildParams& out, Traversal* traversal) {
    // CLI11 has checked the names against the lists while parsing.
    out = o.settings;
    out.kind = parse_structure(o.structure).value_or(StructureKind::Bvh);
    out.bvh = bvh.params;
    // K_T and K_I (--kt, --ki) and the executor (--no-parallel) are every kind's.
    out.kd.cost = bvh.params.cost;
    out.kd.parallel = bvh.params.parallel;
    out.grid.parallel = bvh.params.parallel;
    if (const std::string err = validate(out); !err.empty()) {
        std::cerr << err << "\n";
        return kExitUsage;
    }
    if (!traversal) return kExitOk;
    *traversal = default_traversal(out.kind);
    if (o.traversal == kDacrtName) {
        std::cerr << "--traversal dacrt: divide-and-conquer ray tracing runs on the GPU and "
                     "traverses no structure; bench and render take it with --device gpu\n";
        return kExitUsage;
    }
    if (!o.traversal.empty()) {
        const Traversal t = parse_traversal(out.kind, o.traversal)
                                .value_or(parse_any_traversal(o.traversal).value_or(*traversal));
        if (structure_of(t) != out.kind) {
            std::cerr << "--traversal: " << o.traversal << " is a "
                      << structure_name(structure_of(t)) << " traversal; the "
                      << structure_name(out.kind) << " has " << traversal_names(out.kind) << "\n";
            return kExitUsage;
        }
        if (const std::string why = traversal_refusal(t, out); !why.empty()) {
            std::cerr << "--traversal: " << why << "\n";
            return kExitUsage;
        }
        *traversal = t;
    }
    return kExitOk;
}

int resolve_tracing_options(BuildOptions& build, const StructureOptions& structure,
                            const RayOptions& ray, AccelBuildParams& params, Traversal& traversal) {
    if (const int rc = resolve_build_options(build)) return rc;
    if (const int rc = resolve_structure_options(structure, build, params, &traversal)) return rc;
    if (const int rc = apply_isa_option(ray)) return rc;
    if (const std::string err = check_camera_option(ray.camera); !err.empty()) {
        std::cerr << err << "\n";
        return kExitUsage;
    }
    return kExitOk;
}

std::optional<Scene> load_traceable_scene_or_report(const std::string& spec,
                                                    const AccelBuildParams& params,
                                                    int& exit_code) {
    exit_code = kExitFailure;
    std::optional<Scene> scene = load_scene_or_report(spec);
    if (!scene) return std::nullopt;
    if (scene->size() == 0) {
        std::cerr << scene_display_name(spec) << ": no triangles to trace\n";
        return std::nullopt;
    }
    if (const int fits = check_build_memory_or_report(*scene, params)) {
        exit_code = fits;
        return std::nullopt;
    }
    exit_code = kExitOk;
    return scene;
}

int check_build_memory_or_report(const Scene& scene, const AccelBuildParams& params) {
    const std::string err = check_build_memory(scene.size(), params);
    if (err.empty()) return kExitOk;
    std::cerr << scene_display_name(scene.name) << ": " << err << "\n";
    return kExitFailure;
}

TimedAccel build_accel_with_progress(const Scene& scene, const AccelBuildParams& params) {
    ProgressBar bar("build");
    const auto start = std::chrono::steady_clock::now();
    TimedAccel t;
    t.accel = build_accel(scene, params, bar.job());
    t.seconds = seconds_since(start);
    bar.finish();
    return t;
}

std::string structure_label(const AccelBuildParams& p, const Accel& a) {
    return adapter_of(p.kind).label(p, a);
}

nlohmann::json accel_params_to_json(const AccelBuildParams& p) {
    if (p.kind == StructureKind::Bvh) return params_to_json(p.bvh);
    if (built_by_bvh_builder(p.kind)) {
        nlohmann::json j = params_to_json(p.bvh);
        j["structure"] = structure_name(p.kind);
        return j;
    }
    const StructureAdapter& a = adapter_of(p.kind);
    nlohmann::json j = params_json(a.param_sections(), a.settings(p));
    j["structure"] = structure_name(p.kind);
    return j;
}

nlohmann::json accel_stats_to_json(const AccelStats& s) {
    nlohmann::json j = {{"nodes", s.nodes},
                        {"leaves", s.leaves},
                        {"depth_max", s.depth_max},
                        {"sah_cost", s.cost},
                        {"memory_bytes", s.memory_bytes}};
    for (const StatField& f : s.fields) {
        if (!f.values.empty())
            j[f.key] = f.values;
        else if (f.integer)
            j[f.key] = uint64_t(f.value);
        else
            j[f.key] = f.value;
    }
    return j;
}

}  // namespace accelscope
