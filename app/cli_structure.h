#pragma once
// The structure options `build`, `render`, `bench` and `trace` share (ALGORITHMS.md sections 2
// and 3 beside the BVH options of cli_common.h): --structure bvh|kdtree|grid, --traversal NAME
// (one of that structure's traversals; default: its first choice), the kd-tree parameters
// (--empty-bonus, --kd-max-depth, --kd-min-leaf, --no-ropes; K_T and K_I come from --kt/--ki) and
// the grid parameters (--lambda, --grid-max-res, --box-overlap).
#include <string>

#include "app/cli_common.h"
#include "core/accel/accel_build.h"

namespace accelscope {

struct StructureOptions {
    std::string structure = structure_name(StructureKind::Bvh);
    std::string traversal;  // "" = the structure's default
    KdBuildParams kd;
    bool no_ropes = false;
    GridBuildParams grid;
    bool box_overlap = false;  // grid: reference by bounding-box overlap instead of the exact test
};

// `with_traversal`: also --traversal (commands that trace rays).
void add_structure_options(CLI::App& cmd, StructureOptions& opts, bool with_traversal);

// Call after resolve_build_options(): fills `out` (the BVH parameters from `bvh`) and, when
// asked, the traversal; checks the traversal belongs to the structure and runs validate().
// Returns kExitOk, or prints the problem and returns kExitUsage.
int resolve_structure_options(const StructureOptions& opts, const BuildOptions& bvh,
                              AccelBuildParams& out, Traversal* traversal = nullptr);

// Builds with a progress bar labelled "build" and times it.
struct TimedAccel {
    Accel accel;
    double seconds = 0.0;
};
TimedAccel build_accel_with_progress(const Scene& scene, const AccelBuildParams& params);

// "bvh binned-sah", "kdtree (SAH, Wald-Havran)", "grid 64x64x32": how reports name what was built.
std::string structure_label(const AccelBuildParams& p, const Accel& a);

// The parameters of the kind built, as reports echo them (the BVH keys of params_to_json for a
// BVH).
nlohmann::json accel_params_to_json(const AccelBuildParams& p);
// The statistics with the BVH report's keys (nodes, leaves, depth_max, sah_cost, memory_bytes)
// for every kind, plus the kind's own figures (kd: empty leaves, duplicated references, ropes
// bytes; grid: resolution, cells, references per triangle, ...).
nlohmann::json accel_stats_to_json(const AccelStats& s);

}  // namespace accelscope
