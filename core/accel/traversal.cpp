#include "core/accel/traversal.h"

#include <array>

#include "core/name_table.h"

namespace accelscope {

namespace {
constexpr std::array<StructureKind, 3> kKinds{StructureKind::Bvh, StructureKind::Kdtree,
                                              StructureKind::Grid};
constexpr std::array<Traversal, 9> kAll{
    Traversal::Stack,        Traversal::StackAxis,   Traversal::Stackless,
    Traversal::KdSequential, Traversal::KdRecursive, Traversal::KdRestart,
    Traversal::KdPushDown,   Traversal::KdRopes,     Traversal::GridDda};

std::string join(std::span<const Traversal> ts) {
    std::string s;
    for (Traversal t : ts) s += (s.empty() ? "" : ", ") + std::string(traversal_name(t));
    return s;
}
}  // namespace

namespace {
constexpr NameTable<StructureKind, 3> kKindNames{kKinds, {"bvh", "kdtree", "grid"}};
}  // namespace

std::span<const StructureKind> structure_kinds() { return kKinds; }
const char* structure_name(StructureKind k) { return kKindNames.name(k); }
std::optional<StructureKind> parse_structure(std::string_view name) {
    return kKindNames.parse(name);
}
std::string structure_names() { return kKindNames.joined(); }

std::span<const Traversal> all_traversals() { return kAll; }

std::span<const Traversal> traversals_of(StructureKind k) {
    const std::span<const Traversal> all(kAll);
    switch (k) {
        case StructureKind::Bvh:
            return all.subspan(0, 3);
        case StructureKind::Kdtree:
            return all.subspan(3, 5);
        case StructureKind::Grid:
            return all.subspan(8, 1);
    }
    return {};
}

StructureKind structure_of(Traversal t) {
    if (t <= Traversal::Stackless) return StructureKind::Bvh;
    if (t <= Traversal::KdRopes) return StructureKind::Kdtree;
    return StructureKind::Grid;
}

Traversal default_traversal(StructureKind k) {
    switch (k) {
        case StructureKind::Kdtree:
            return Traversal::KdRecursive;
        case StructureKind::Grid:
            return Traversal::GridDda;
        case StructureKind::Bvh:
            break;
    }
    return Traversal::Stack;
}

std::optional<BvhTraversal> bvh_traversal(Traversal t) {
    if (structure_of(t) != StructureKind::Bvh) return std::nullopt;
    return BvhTraversal(uint8_t(t));
}

std::optional<KdTraversal> kd_traversal(Traversal t) {
    if (structure_of(t) != StructureKind::Kdtree) return std::nullopt;
    return KdTraversal(uint8_t(t) - uint8_t(Traversal::KdSequential));
}

const char* traversal_name(Traversal t) {
    if (const auto b = bvh_traversal(t)) return traversal_name(*b);
    if (const auto k = kd_traversal(t)) return kd_traversal_name(*k);
    return "dda";
}

std::optional<Traversal> parse_any_traversal(std::string_view name) {
    for (Traversal t : kAll)
        if (name == traversal_name(t)) return t;
    return std::nullopt;
}

std::string traversal_names(StructureKind k) { return join(traversals_of(k)); }
std::string all_traversal_names() { return join(kAll); }

}  // namespace accelscope
