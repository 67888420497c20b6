#pragma once
// The BVH build settings a user edits (CLI, Structure panel, JSON): the builder and every
// builder's parameters, each described once in the parameter table (bvh_param_sections()).
// Each builder takes only its own Config, made from these settings (docs/algorithms.md 4-6).
#include <cstdint>
#include <span>
#include <string>

#include "core/bvh/build/builders.h"
#include "core/bvh/build/top_down_config.h"
#include "core/bvh/insertion/insertion_config.h"
#include "core/bvh/insertion/insertion_params.h"
#include "core/cost/sah_cost.h"
#include "core/params/param_table.h"

namespace accelscope {

struct BvhBuildParams {
    BvhBuilder builder = BvhBuilder::BinnedSah;
    SahCost cost;             // the SAH builders' split and termination decisions, every report
    uint32_t max_leaf = 4;    // a leaf never holds more (range 1..kMaxLeafLimit)
    uint32_t min_leaf = 1;    // SAH builders do not split nodes with <= min_leaf primitives
    uint32_t bins = 16;       // binned SAH: bins per axis (range 2..kMaxBins)
    uint32_t max_depth = 64;  // deeper nodes become leaves (range 1..kMaxDepth)
    bool parallel = true;     // the top-down builders' executor: oneTBB tasks, or one thread
    // insertion-opt: the builder of the initial tree (a row with seeds_bhh13).
    BvhBuilder insertion_from = BvhBuilder::BinnedSah;
    InsertionOptParams insertion;   // insertion-opt passes; incremental: its global updates
    IncrementalParams incremental;  // incremental: order, update schedule, parallel variant

    static constexpr uint32_t kMaxLeafLimit = 1u << 20;
    static constexpr uint32_t kMaxBins = 1024;
    static constexpr uint32_t kMaxDepth = 128;

    // Each builder's Config from these settings.
    TopDownConfig top_down() const { return {max_leaf, min_leaf, max_depth}; }
    SahConfig sah() const { return {top_down(), cost}; }
    BinnedSahConfig binned_sah() const { return {sah(), bins}; }
    IncrementalConfig incremental_config() const {
        return {incremental, insertion, cost, max_leaf, max_depth};
    }
    InsertionOptConfig insertion_opt() const { return {insertion, cost, max_leaf, max_depth}; }
};

// The builder whose tree the settings build: the builder itself, or insertion-opt's initial one.
BvhBuilder tree_builder(const BvhBuildParams& p);
// Which shared parameters that tree depends on (builder_row(tree_builder(p)).reads).
BvhParamUse param_use(const BvhBuildParams& p);
// The parameters a build uses, for reports: "kt 1, ki 1, max-leaf 4, min-leaf 1, bins 16,
// max-depth 64, parallel" (incremental: "... sequential insertion"; insertion-opt adds how its
// passes run).
std::string parameter_summary(const BvhBuildParams& p);

// The parameter table: the shared rows, then insertion-opt's "from", BHH15's and BHH13's rows.
std::span<const ParamSection> bvh_param_sections();
std::span<const ParamRow> insertion_opt_param_rows();  // over InsertionOptParams
std::span<const ParamRow> incremental_param_rows();    // over IncrementalParams

// Empty when valid; otherwise a message naming the parameter, its value and the valid range.
std::string validate(const BvhBuildParams& p);
std::string validate(const InsertionOptParams& p);
std::string validate(const IncrementalParams& p);

}  // namespace accelscope
