#pragma once
// Every acceleration structure and every traversal algorithm by name (ALGORITHMS.md sections 2,
// 3 and 7), so `build`, `render`, `bench`, `trace`, the renderer and the tests name them alike:
//
//   structure  traversals
//   bvh        stack, stack-axis, stackless                    (core/bvh/traverse/traversal_kind.h)
//   kdtree     sequential, recursive, restart, push-down, ropes (core/kdtree/kd_traversal_kind.h)
//   grid       dda                                              (core/grid/grid_traverse.h)
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/bvh/traverse/traversal_kind.h"
#include "core/kdtree/kd_traversal_kind.h"

namespace accelscope {

enum class StructureKind : uint8_t { Bvh, Kdtree, Grid };

std::span<const StructureKind> structure_kinds();
const char* structure_name(StructureKind k);  // "bvh", "kdtree", "grid"
std::optional<StructureKind> parse_structure(std::string_view name);
std::string structure_names();  // comma-separated

enum class Traversal : uint8_t {
    Stack,
    StackAxis,
    Stackless,  // BVH
    KdSequential,
    KdRecursive,
    KdRestart,
    KdPushDown,
    KdRopes,  // kd-tree
    GridDda,  // uniform grid
};

std::span<const Traversal> all_traversals();
std::span<const Traversal> traversals_of(StructureKind k);
StructureKind structure_of(Traversal t);
Traversal default_traversal(StructureKind k);  // stack, recursive, dda
const char* traversal_name(Traversal t);
std::optional<Traversal> parse_any_traversal(std::string_view name);
std::string traversal_names(StructureKind k);  // comma-separated names of k's traversals
std::string all_traversal_names();

inline Traversal to_traversal(BvhTraversal t) { return Traversal(uint8_t(t)); }
inline Traversal to_traversal(KdTraversal t) {
    return Traversal(uint8_t(Traversal::KdSequential) + uint8_t(t));
}
// The BVH / kd-tree traversal a unified one names (nullopt: another structure's).
std::optional<BvhTraversal> bvh_traversal(Traversal t);
std::optional<KdTraversal> kd_traversal(Traversal t);

}  // namespace accelscope
