#pragma once
// Parameters of every BVH builder (ALGORITHMS.md sections 1 and 4), with documented defaults.
// The UI edits this struct, the CLI parses it, JSON reports echo it.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/bvh/insertion/insertion_params.h"
#include "core/cost/sah_cost.h"

namespace accelscope {

enum class BvhBuilder {
    MedianSpatial,  // split the centroid box at the middle of its longest axis
    MedianObject,   // split the centroid-sorted list in half on the longest axis
    SweepSah,       // full sweep over all centroid-sorted positions on all three axes
    BinnedSah,      // Wald 2007 binning, parallel top levels (the default)
    InsertionOpt,   // BHH13: the tree of `insertion_from`, optimised by re-insertions
    Incremental,    // BHH15: primitives inserted one by one, with global BHH13 updates
};

struct BvhBuildParams {
    BvhBuilder builder = BvhBuilder::BinnedSah;
    SahCost cost;           // used by the SAH builders' split and termination decisions
    uint32_t max_leaf = 4;  // a leaf never holds more (range 1..kMaxLeafLimit)
    uint32_t min_leaf = 1;  // SAH builders do not split nodes with <= min_leaf primitives
    uint32_t bins = 16;     // binned SAH: bins per axis (range 2..kMaxBins)
    uint32_t max_depth =
        64;  // inner-node depth limit; deeper nodes become leaves (range 1..kMaxDepth)
    bool parallel = true;  // oneTBB tasks for the top levels (and parallel binning of big nodes)
    // insertion-opt: the builder of the initial tree (any top-down builder or incremental).
    BvhBuilder insertion_from = BvhBuilder::BinnedSah;
    InsertionOptParams insertion;   // insertion-opt passes; incremental: its global updates
    IncrementalParams incremental;  // incremental: order, update schedule, parallel variant

    static constexpr uint32_t kMaxLeafLimit = 1u << 20;
    static constexpr uint32_t kMaxBins = 1024;
    static constexpr uint32_t kMaxDepth = 128;
};

const char* builder_name(BvhBuilder b);
std::optional<BvhBuilder> parse_builder(std::string_view name);
// All builder names, comma-separated, for help texts and error messages.
std::string builder_names();
// The builders insertion-opt can start from (all but insertion-opt itself), comma-separated.
std::string insertion_from_names();

// Which of the shared parameters a build uses. The tree is built top-down by the builder itself,
// or by insertion-opt's initial builder: bins only matter to binned SAH, min-leaf to the SAH
// builders (the medians make every node of max-leaf or fewer primitives a leaf anyway), the oneTBB
// tasks (`parallel`) to a top-down builder (incremental has a parallel variant of its own,
// IncrementalParams::parallel). The explorer greys out the others, the reports leave them out.
struct BvhParamUse {
    bool bins = false;
    bool min_leaf = false;
    bool parallel = false;
};
BvhParamUse param_use(const BvhBuildParams& p);
// The parameters a build uses, for reports: "kt 1, ki 1, max-leaf 4, min-leaf 1, bins 16,
// max-depth 64, parallel" (incremental: "... sequential insertion"; insertion-opt adds how its
// passes run).
std::string parameter_summary(const BvhBuildParams& p);

// Empty when valid; otherwise a message naming the parameter, its value and the valid range.
std::string validate(const BvhBuildParams& p);

}  // namespace accelscope
