#pragma once
// The structure options `build`, `render`, `bench` and `trace` share, beside the BVH options of
// cli_common.h: --structure (one of the kind table's names), --traversal (one of that kind's
// traversals; default: its default one) and every other kind's parameter-table rows (the
// kd-tree's --empty-bonus ..., the grid's --lambda ...; K_T, K_I and --no-parallel are the BVH's).
#include <string>

#include "app/cli/cli_common.h"
#include "app/cli/cli_ray_options.h"
#include "core/accel/accel_build.h"
#include "core/accel/traversals.h"

namespace accelscope {

// `--traversal dacrt`: divide-and-conquer ray tracing on the GPU (render/gpu_dacrt.h), which
// traverses no structure; bench and render take it with --device gpu (take_dacrt_traversal).
inline constexpr const char* kDacrtName = "dacrt";

struct StructureOptions {
    std::string structure = "bvh";
    std::string traversal;      // "" = the structure's default
    AccelBuildParams settings;  // the kinds' parameters the options fill (not the BVH's)
};

// `with_traversal`: also --traversal (commands that trace rays).
void add_structure_options(CLI::App& cmd, StructureOptions& opts, bool with_traversal);

// Call after resolve_build_options(): fills `out` (the BVH parameters from `bvh`; K_T, K_I and
// the executor shared by every kind) and, when asked, the traversal; checks the traversal
// belongs to the structure and can run on it, and runs validate(). Returns kExitOk, or prints
// the problem and returns kExitUsage.
int resolve_structure_options(const StructureOptions& opts, const BuildOptions& bvh,
                              AccelBuildParams& out, Traversal* traversal = nullptr);

// What every command that traces rays checks before loading: the build and structure options
// (resolve_build_options, resolve_structure_options with the traversal), the ISA and the
// --camera spec. kExitOk, or the printed problem's exit code.
int resolve_tracing_options(BuildOptions& build, const StructureOptions& structure,
                            const RayOptions& ray, AccelBuildParams& params, Traversal& traversal);

// Loads a scene to trace: nullopt after printing the problem (exit_code set) when it does not
// load, has no triangles (the benchmark camera is defined by the scene bounds, which an empty
// scene lacks) or its build would not fit in memory (check_build_memory_or_report).
std::optional<Scene> load_traceable_scene_or_report(const std::string& spec,
                                                    const AccelBuildParams& params, int& exit_code);

// Call after loading, before building: kExitOk when the build's memory estimate fits
// (core/accel/accel_build.h check_build_memory); else prints the refusal and returns kExitFailure.
int check_build_memory_or_report(const Scene& scene, const AccelBuildParams& params);

// Builds with a progress bar labelled "build" and times it. A stopped build (Ctrl-C) gives an
// empty structure: check interrupted() before using it.
struct TimedAccel {
    Accel accel;
    double seconds = 0.0;
};
TimedAccel build_accel_with_progress(const Scene& scene, const AccelBuildParams& params);

// "bvh binned-sah", "kdtree (SAH, Wald-Havran O(N log N))", "grid 64x64x32": how reports name
// what was built (the kind's adapter).
std::string structure_label(const AccelBuildParams& p, const Accel& a);

// The parameters of the kind built, as reports echo them (its parameter table by key, with
// "structure"; a BVH's are params_to_json's).
nlohmann::json accel_params_to_json(const AccelBuildParams& p);
// The statistics with the BVH report's keys (nodes, leaves, depth_max, sah_cost, memory_bytes)
// for every kind, plus the kind's own fields (kd: empty leaves, duplicated references, ropes
// bytes; grid: resolution, cells, references per triangle, ...).
nlohmann::json accel_stats_to_json(const AccelStats& s);

}  // namespace accelscope
