#pragma once
// The BVH builders, one table row each (docs/architecture.md "Registries"): the CLI's --builder,
// the Structure panel, validation, the JSON reports and the tests iterate the rows. A new builder
// is one file with its build function plus one enum value and one row in builders.cpp.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/bvh/build/builder_id.h"

namespace accelscope {

struct Bvh;
struct BuildPrims;
struct BvhBuildParams;
struct BvhBuildLog;
class Executor;
struct JobControl;

// Which of the shared parameters a builder's tree depends on (the explorer greys out the others,
// the reports leave them out): bins, min-leaf, and the executor (`parallel`: oneTBB tasks).
struct BvhParamUse {
    bool bins = false;
    bool min_leaf = false;
    bool parallel = false;
};

// The builder of the row with the settings it reads (its row adapter makes the builder's own
// Config from them). `log` may be null. A stopped job gives an empty Bvh.
using BvhBuildFn = Bvh (*)(const BuildPrims& prims, const BvhBuildParams& settings,
                           const Executor& exec, const JobControl& job, BvhBuildLog* log);

struct BuilderRow {
    BvhBuilder id;
    const char* name;     // CLI, JSON and menus: "binned-sah"
    const char* summary;  // one line for --help and tooltips
    BvhParamUse reads{};
    bool seeds_bhh13 = true;   // insertion-opt can start from its tree
    bool insertion = false;    // reads the BHH13 pass parameters (InsertionOptParams)
    bool incremental = false;  // reads the BHH15 parameters (IncrementalParams)
    bool gpu = false;          // built on the GPU by the registered backend (gpu_bvh_backend.h)
    // Peak memory of the build beyond the scene, per triangle, for the check before a build
    // (core/exec/memory_budget.h): measured peak RSS over `info` of a 1M-triangle sphere, times
    // about 1.5 for scenes less even. insertion-opt adds its initial builder's.
    uint32_t peak_bytes_per_triangle = 0;
    BvhBuildFn build = nullptr;
};

// Every builder, in menu order.
std::span<const BuilderRow> bvh_builders();
const BuilderRow& builder_row(BvhBuilder b);

const char* builder_name(BvhBuilder b);
std::optional<BvhBuilder> parse_builder(std::string_view name);
// All builder names by enum value (the parameter table's choices).
std::span<const char* const> builder_name_list();
// All builder names, comma-separated, for help texts and error messages.
std::string builder_names();
// The builders insertion-opt can start from, comma-separated.
std::string insertion_from_names();

// The builder whose tree the settings build: the builder itself, or insertion-opt's initial one.
BvhBuilder tree_builder(const BvhBuildParams& p);
// Which shared parameters that tree depends on (builder_row(tree_builder(p)).reads).
BvhParamUse param_use(const BvhBuildParams& p);
// The parameters a build uses, for reports: "kt 1, ki 1, max-leaf 4, min-leaf 1, bins 16,
// max-depth 64, parallel" (incremental: "... sequential insertion"; insertion-opt adds how its
// passes run).
std::string parameter_summary(const BvhBuildParams& p);

}  // namespace accelscope
