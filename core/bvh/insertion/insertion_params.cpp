#include "core/bvh/insertion/insertion_params.h"

#include <sstream>

namespace accelscope {

namespace {
constexpr std::pair<InsertionMeasure, const char*> kMeasures[] = {
    {InsertionMeasure::Comb, "comb"},     {InsertionMeasure::Sum, "sum"},
    {InsertionMeasure::Min, "min"},       {InsertionMeasure::Area, "area"},
    {InsertionMeasure::Random, "random"},
};
constexpr std::pair<InsertionOrder, const char*> kOrders[] = {
    {InsertionOrder::Input, "input"},
    {InsertionOrder::Random, "random"},
    {InsertionOrder::Morton, "morton"},
};

template <class E, size_t N>
const char* name_of(const std::pair<E, const char*> (&table)[N], E v) {
    for (const auto& e : table)
        if (e.first == v) return e.second;
    return "unknown";
}
template <class E, size_t N>
std::optional<E> parse_of(const std::pair<E, const char*> (&table)[N], std::string_view s) {
    for (const auto& e : table)
        if (s == e.second) return e.first;
    return std::nullopt;
}
template <class E, size_t N>
std::string names_of(const std::pair<E, const char*> (&table)[N]) {
    std::string s;
    for (const auto& e : table) {
        if (!s.empty()) s += ", ";
        s += e.second;
    }
    return s;
}

struct RangeCheck {
    std::ostringstream err;
    RangeCheck() { err.precision(10); }
    void operator()(const char* name, double v, double lo, double hi) {
        if (err.tellp() == 0 && !(v >= lo && v <= hi))
            err << name << " = " << v << " is outside the valid range [" << lo << ", " << hi << "]";
    }
};
}  // namespace

const char* measure_name(InsertionMeasure m) { return name_of(kMeasures, m); }
std::optional<InsertionMeasure> parse_measure(std::string_view n) { return parse_of(kMeasures, n); }
std::string measure_names() { return names_of(kMeasures); }
const char* order_name(InsertionOrder o) { return name_of(kOrders, o); }
std::optional<InsertionOrder> parse_order(std::string_view n) { return parse_of(kOrders, n); }
std::string order_names() { return names_of(kOrders); }

std::string validate(const InsertionOptParams& p) {
    RangeCheck check;
    if (p.batch_count == 0) check("batch", p.batch_fraction, 1e-9, 1.0);
    check("passes", p.max_passes, 0, InsertionOptParams::kMaxPasses);
    check("min-improvement", p.min_improvement, 0.0, 1.0);
    check("window", p.window, 1, InsertionOptParams::kMaxWindow);
    check("time-budget", p.time_budget_seconds, 0.0, 1e9);
    check("parallel-round", p.parallel_round, 0, InsertionOptParams::kMaxRound);
    return check.err.str();
}

std::string validate(const IncrementalParams& p) {
    RangeCheck check;
    if (p.update_growth != 0.0)
        check("update-growth", p.update_growth, IncrementalParams::kMinGrowth,
              IncrementalParams::kMaxGrowth);
    check("update-passes", p.update_passes, 0, InsertionOptParams::kMaxPasses);
    check("parallel-batch", p.parallel_batch, 1, IncrementalParams::kMaxBatch);
    std::string s = check.err.str();
    if (!s.empty() && p.update_growth != 0.0 && s.rfind("update-growth", 0) == 0)
        s += " (or 0 = only at the end)";
    return s;
}

}  // namespace accelscope
