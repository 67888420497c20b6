#include "core/kdtree/kd_traversal_kind.h"

namespace accelscope {

namespace {
struct Entry {
    KdTraversal traversal;
    const char* name;
};
constexpr Entry kTraversals[] = {
    {KdTraversal::Sequential, "sequential"}, {KdTraversal::Recursive, "recursive"},
    {KdTraversal::Restart, "restart"},       {KdTraversal::PushDown, "push-down"},
    {KdTraversal::Ropes, "ropes"},
};
constexpr KdTraversal kAll[] = {KdTraversal::Sequential, KdTraversal::Recursive,
                                KdTraversal::Restart, KdTraversal::PushDown, KdTraversal::Ropes};
}  // namespace

std::span<const KdTraversal> kd_traversals() { return kAll; }

const char* kd_traversal_name(KdTraversal t) {
    for (const auto& e : kTraversals)
        if (e.traversal == t) return e.name;
    return "unknown";
}

std::optional<KdTraversal> parse_kd_traversal(std::string_view name) {
    for (const auto& e : kTraversals)
        if (name == e.name) return e.traversal;
    return std::nullopt;
}

std::string kd_traversal_names() {
    std::string s;
    for (const auto& e : kTraversals) {
        if (!s.empty()) s += ", ";
        s += e.name;
    }
    return s;
}

}  // namespace accelscope
