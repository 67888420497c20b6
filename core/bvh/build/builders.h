#pragma once
// The BVH builders, one table row each (docs/architecture.md "Registries"): the CLI's --builder,
// the Structure panel, validation, the JSON reports and the tests iterate the rows. A new builder
// is one file with its build function plus one enum value and one row in builders.cpp.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace accelscope {

struct Bvh;
struct BuildPrims;
struct BvhBuildParams;
struct BvhBuildLog;
class Executor;
struct JobControl;

enum class BvhBuilder : uint8_t {
    MedianSpatial,  // split the centroid box at the middle of its longest axis
    MedianObject,   // split the centroid-sorted list in half on the longest axis
    SweepSah,       // full sweep over all centroid-sorted positions on all three axes
    BinnedSah,      // Wald 2007 binning, parallel top levels (the default)
    InsertionOpt,   // BHH13: the tree of `insertion_from`, optimised by re-insertions
    Incremental,    // BHH15: primitives inserted one by one, with global BHH13 updates
    Lbvh,           // Karras 2012: Morton codes, radix tree, leaves collapsed to max-leaf
};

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

}  // namespace accelscope
