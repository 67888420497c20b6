#include "app/cli_structure.h"

#include <iostream>

namespace accelscope {

namespace {
std::vector<std::string> names_of_all_traversals() {
    std::vector<std::string> names;
    for (Traversal t : all_traversals()) names.emplace_back(traversal_name(t));
    return names;
}
}  // namespace

void add_structure_options(CLI::App& cmd, StructureOptions& o, bool with_traversal) {
    std::vector<std::string> kinds;
    for (StructureKind k : structure_kinds()) kinds.emplace_back(structure_name(k));
    cmd.add_option("--structure", o.structure, "acceleration structure: " + structure_names())
        ->check(CLI::IsMember(kinds))
        ->capture_default_str();
    if (with_traversal) {
        std::string help = "traversal (default: the structure's first):";
        for (StructureKind k : structure_kinds())
            help += std::string(" ") + structure_name(k) + ": " + traversal_names(k) + ";";
        cmd.add_option("--traversal", o.traversal, help)
            ->check(CLI::IsMember(names_of_all_traversals()));
    }
    cmd.add_option("--empty-bonus", o.kd.empty_bonus,
                   "kdtree: SAH cost factor off for a split with an empty side, in [0, 1)")
        ->capture_default_str();
    cmd.add_option("--kd-max-depth", o.kd.max_depth, "kdtree: depth limit (0 = 8 + 1.3 log2 N)")
        ->capture_default_str();
    cmd.add_option("--kd-min-leaf", o.kd.min_leaf,
                   "kdtree: nodes with this many primitives or fewer become leaves")
        ->capture_default_str();
    cmd.add_flag("--no-ropes", o.no_ropes,
                 "kdtree: build no ropes (the ropes traversal then needs them: refused)");
    cmd.add_option("--lambda", o.grid.lambda, "grid: density, about lambda * N cells")
        ->capture_default_str();
    cmd.add_option("--grid-max-res", o.grid.max_resolution, "grid: cells per axis at most")
        ->capture_default_str();
    cmd.add_flag(
        "--box-overlap", o.box_overlap,
        "grid: reference a triangle in every cell its bounding box overlaps (default: exact test)");
}

int resolve_structure_options(const StructureOptions& o, const BuildOptions& bvh,
                              AccelBuildParams& out, Traversal* traversal) {
    // CLI11 has checked the names against the lists while parsing.
    out.kind = parse_structure(o.structure).value_or(StructureKind::Bvh);
    out.bvh = bvh.params;
    out.kd = o.kd;
    out.kd.cost = bvh.params.cost;
    out.kd.ropes = !o.no_ropes;
    out.grid = o.grid;
    out.grid.exact_overlap = !o.box_overlap;
    if (const std::string err = validate(out); !err.empty()) {
        std::cerr << err << "\n";
        return kExitUsage;
    }
    if (!traversal) return kExitOk;
    *traversal = default_traversal(out.kind);
    if (!o.traversal.empty()) {
        const Traversal t = parse_any_traversal(o.traversal).value_or(*traversal);
        if (structure_of(t) != out.kind) {
            std::cerr << "--traversal: " << o.traversal << " is a "
                      << structure_name(structure_of(t)) << " traversal; the "
                      << structure_name(out.kind) << " has " << traversal_names(out.kind) << "\n";
            return kExitUsage;
        }
        if (t == Traversal::KdRopes && o.no_ropes) {
            std::cerr
                << "--traversal: ropes needs the kd-tree's ropes, which --no-ropes leaves out\n";
            return kExitUsage;
        }
        *traversal = t;
    }
    return kExitOk;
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
    switch (p.kind) {
        case StructureKind::Bvh:
            return std::string("bvh ") + builder_name(p.bvh.builder);
        case StructureKind::Kdtree:
            return "kdtree (SAH, Wald-Havran O(N log N))";
        case StructureKind::Grid:
            return "grid " + std::to_string(a.grid->res.x) + "x" + std::to_string(a.grid->res.y) +
                   "x" + std::to_string(a.grid->res.z);
    }
    return "?";
}

nlohmann::json accel_params_to_json(const AccelBuildParams& p) {
    switch (p.kind) {
        case StructureKind::Bvh:
            return params_to_json(p.bvh);
        case StructureKind::Kdtree:
            return {{"structure", "kdtree"},       {"kt", p.kd.cost.kt},
                    {"ki", p.kd.cost.ki},          {"empty_bonus", p.kd.empty_bonus},
                    {"max_depth", p.kd.max_depth}, {"min_leaf", p.kd.min_leaf},
                    {"ropes", p.kd.ropes}};
        case StructureKind::Grid:
            return {{"structure", "grid"},
                    {"lambda", p.grid.lambda},
                    {"exact_overlap", p.grid.exact_overlap},
                    {"max_resolution", p.grid.max_resolution}};
    }
    return {};
}

nlohmann::json accel_stats_to_json(const AccelStats& s) {
    nlohmann::json j = {{"nodes", s.nodes},
                        {"leaves", s.leaves},
                        {"depth_max", s.depth_max},
                        {"sah_cost", s.cost},
                        {"memory_bytes", s.memory_bytes}};
    if (s.kd) {
        j["inner"] = s.kd->inner;
        j["empty_leaves"] = s.kd->empty_leaves;
        j["references"] = s.kd->references;
        j["duplicated_refs"] = s.kd->duplicated_refs;
        j["depth_avg"] = s.kd->depth_avg;
        j["ropes_bytes"] = s.kd->ropes_bytes;
    }
    if (s.grid) {
        j["resolution"] = {s.grid->res.x, s.grid->res.y, s.grid->res.z};
        j["cells"] = s.grid->cells;
        j["nonempty_cells"] = s.grid->nonempty_cells;
        j["references"] = s.grid->references;
        j["refs_per_triangle"] = s.grid->refs_per_triangle;
        j["max_refs"] = s.grid->max_refs;
        j["expected_cells"] = s.grid->expected_cells;
        j["expected_refs"] = s.grid->expected_refs;
    }
    if (s.bvh) {
        j["inner"] = s.bvh->inner;
        j["depth_avg"] = s.bvh->depth_avg;
    }
    return j;
}

}  // namespace accelscope
