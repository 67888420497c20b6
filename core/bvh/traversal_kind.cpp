#include "core/bvh/traversal_kind.h"

namespace accelscope {

namespace {
struct TraversalEntry {
    BvhTraversal traversal;
    const char* name;
};
constexpr TraversalEntry kTraversals[] = {
    {BvhTraversal::Stack, "stack"},
    {BvhTraversal::StackAxis, "stack-axis"},
    {BvhTraversal::Stackless, "stackless"},
};
constexpr BvhTraversal kAll[] = {BvhTraversal::Stack, BvhTraversal::StackAxis,
                                 BvhTraversal::Stackless};
}  // namespace

std::span<const BvhTraversal> bvh_traversals() { return kAll; }

const char* traversal_name(BvhTraversal t) {
    for (const auto& e : kTraversals)
        if (e.traversal == t) return e.name;
    return "unknown";
}

std::optional<BvhTraversal> parse_traversal(std::string_view name) {
    for (const auto& e : kTraversals)
        if (name == e.name) return e.traversal;
    return std::nullopt;
}

std::string traversal_names() {
    std::string s;
    for (const auto& e : kTraversals) {
        if (!s.empty()) s += ", ";
        s += e.name;
    }
    return s;
}

}  // namespace accelscope
