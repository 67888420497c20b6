#pragma once
// The kd-tree traversal algorithms by name, and one dispatch for the renderer, the CLI and the
// tests (ALGORITHMS.md section 3), like core/bvh/traverse/traversal_kind.h for the BVH:
//
//   sequential  Kaplan 1985: point location from the root for every leaf (kd_traverse_sequential.h)
//   recursive   Havran's TA_B^rec with a stack of far children (kd_traverse_recursive.h)
//   restart     Foley & Sugerman 2005 kd-restart (kd_traverse_restart.h)
//   push-down   Foley & Sugerman 2005 kd-push-down (kd_traverse_pushdown.h)
//   ropes       neighbour links per leaf face (kd_traverse_ropes.h; needs a tree with ropes)
//
// All return the same closest hit as brute force (same prim and t, tie rule of closer()).
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/kdtree/kd_traverse_pushdown.h"
#include "core/kdtree/kd_traverse_recursive.h"
#include "core/kdtree/kd_traverse_restart.h"
#include "core/kdtree/kd_traverse_ropes.h"
#include "core/kdtree/kd_traverse_sequential.h"

namespace accelscope {

enum class KdTraversal : uint8_t { Sequential, Recursive, Restart, PushDown, Ropes };

// Every traversal, in the order of the enum (for help texts, menus and tests).
std::span<const KdTraversal> kd_traversals();
const char* kd_traversal_name(KdTraversal t);
std::optional<KdTraversal> parse_kd_traversal(std::string_view name);
// All names, comma-separated, for help texts and error messages.
std::string kd_traversal_names();

template <class Observer>
bool intersect_closest(KdTraversal t, const KdTree& tree, const Triangle* tris, const Ray& ray,
                       Hit& hit, Observer& obs) {
    switch (t) {
        case KdTraversal::Sequential:
            return intersect_closest_kd_sequential(tree, tris, ray, hit, obs);
        case KdTraversal::Restart:
            return intersect_closest_kd_restart(tree, tris, ray, hit, obs);
        case KdTraversal::PushDown:
            return intersect_closest_kd_pushdown(tree, tris, ray, hit, obs);
        case KdTraversal::Ropes:
            return intersect_closest_kd_ropes(tree, tris, ray, hit, obs);
        case KdTraversal::Recursive:
            break;
    }
    return intersect_closest_kd_recursive(tree, tris, ray, hit, obs);
}

inline bool intersect_closest(KdTraversal t, const KdTree& tree, const Triangle* tris,
                              const Ray& ray, Hit& hit) {
    NullObserver obs;
    return intersect_closest(t, tree, tris, ray, hit, obs);
}

// Any hit in [ray.tmin, ray.tmax]: every variant uses the recursive traversal's any-hit walk
// (the stack-less variants have no separate any-hit code).
template <class Observer>
bool intersect_any(KdTraversal, const KdTree& tree, const Triangle* tris, const Ray& ray,
                   Observer& obs) {
    return intersect_any_kd_recursive(tree, tris, ray, obs);
}

}  // namespace accelscope
