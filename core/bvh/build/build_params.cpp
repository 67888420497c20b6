#include "core/bvh/build/build_params.h"

#include <cmath>
#include <sstream>

namespace accelscope {

namespace {
struct BuilderEntry {
    BvhBuilder builder;
    const char* name;
};
constexpr BuilderEntry kBuilders[] = {
    {BvhBuilder::MedianSpatial, "median-spatial"}, {BvhBuilder::MedianObject, "median-object"},
    {BvhBuilder::SweepSah, "sweep-sah"},           {BvhBuilder::BinnedSah, "binned-sah"},
    {BvhBuilder::InsertionOpt, "insertion-opt"},   {BvhBuilder::Incremental, "incremental"},
};
}  // namespace

const char* builder_name(BvhBuilder b) {
    for (const auto& e : kBuilders)
        if (e.builder == b) return e.name;
    return "unknown";
}

std::optional<BvhBuilder> parse_builder(std::string_view name) {
    for (const auto& e : kBuilders)
        if (name == e.name) return e.builder;
    return std::nullopt;
}

std::string builder_names() {
    std::string s;
    for (const auto& e : kBuilders) {
        if (!s.empty()) s += ", ";
        s += e.name;
    }
    return s;
}

std::string insertion_from_names() {
    std::string s;
    for (const auto& e : kBuilders) {
        if (e.builder == BvhBuilder::InsertionOpt) continue;
        if (!s.empty()) s += ", ";
        s += e.name;
    }
    return s;
}

BvhParamUse param_use(const BvhBuildParams& p) {
    const BvhBuilder tree = p.builder == BvhBuilder::InsertionOpt ? p.insertion_from : p.builder;
    const bool top_down = tree != BvhBuilder::Incremental && tree != BvhBuilder::InsertionOpt;
    const bool sah = tree == BvhBuilder::BinnedSah || tree == BvhBuilder::SweepSah;
    return {tree == BvhBuilder::BinnedSah, sah, top_down};
}

std::string parameter_summary(const BvhBuildParams& p) {
    const BvhParamUse use = param_use(p);
    std::ostringstream s;
    s << "kt " << p.cost.kt << ", ki " << p.cost.ki << ", max-leaf " << p.max_leaf;
    if (use.min_leaf) s << ", min-leaf " << p.min_leaf;
    if (use.bins) s << ", bins " << p.bins;
    s << ", max-depth " << p.max_depth << ", ";
    if (use.parallel)
        s << (p.parallel ? "parallel" : "sequential");
    else
        s << (p.incremental.parallel ? "parallel insertion" : "sequential insertion");
    if (p.builder == BvhBuilder::InsertionOpt) {
        if (p.insertion.parallel_round > 0)
            s << ", parallel passes (rounds of " << p.insertion.parallel_round << ")";
        else
            s << ", sequential passes";
    }
    return s.str();
}

std::string validate(const BvhBuildParams& p) {
    std::ostringstream err;
    err.precision(10);  // integers up to 2^20 print as integers, not in exponent form
    auto check_range = [&](const char* name, double v, double lo, double hi) {
        if (err.tellp() == 0 && !(v >= lo && v <= hi))
            err << name << " = " << v << " is outside the valid range [" << lo << ", " << hi << "]";
    };
    check_range("kt", p.cost.kt, 0.0, 1e6);
    check_range("ki", p.cost.ki, 1e-6, 1e6);
    check_range("max-leaf", p.max_leaf, 1, BvhBuildParams::kMaxLeafLimit);
    check_range("min-leaf", p.min_leaf, 1, p.max_leaf);
    check_range("bins", p.bins, 2, BvhBuildParams::kMaxBins);
    check_range("max-depth", p.max_depth, 1, BvhBuildParams::kMaxDepth);
    if (err.tellp() == 0 && p.insertion_from == BvhBuilder::InsertionOpt)
        err << "from = " << builder_name(p.insertion_from)
            << " is not a valid initial builder; valid: " << insertion_from_names();
    if (err.tellp() != 0) return err.str();
    if (std::string e = validate(p.insertion); !e.empty()) return e;
    return validate(p.incremental);
}

}  // namespace accelscope
