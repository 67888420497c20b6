#pragma once
// The BVH traversal algorithms by name, and one dispatch used by `render`, `bench`, `trace`, the
// renderer and the tests (ALGORITHMS.md section 7), so a new variant is added in one place.
//
//   stack       distance-ordered stack traversal (traverse_stack.h): both child boxes tested at
//               the parent, the nearer hit child first
//   stack-axis  axis-ordered stack traversal (traverse_stack_axis.h): children ordered by the
//               ray direction's sign on the split axis, a box tested when its node is visited
//   stackless   HDW11 stack-less traversal with parent pointers (traverse_stackless.h): the same
//               box and primitive tests as stack-axis, no stack, about twice the steps
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/bvh/traverse/traverse_stack.h"
#include "core/bvh/traverse/traverse_stack_axis.h"
#include "core/bvh/traverse/traverse_stackless.h"

namespace accelscope {

enum class BvhTraversal : uint8_t { Stack, StackAxis, Stackless };

// Every traversal, in the order of the enum (for help texts, menus and tests).
std::span<const BvhTraversal> bvh_traversals();
const char* traversal_name(BvhTraversal t);
std::optional<BvhTraversal> parse_traversal(std::string_view name);
// All names, comma-separated, for help texts and error messages.
std::string traversal_names();

// Closest hit with the chosen traversal; all three return the same hit (same tie rule).
template <class Observer>
bool intersect_closest(BvhTraversal t, const Bvh& bvh, const Triangle* tris, const Ray& ray,
                       Hit& hit, Observer& obs) {
    switch (t) {
        case BvhTraversal::StackAxis:
            return intersect_closest_stack_axis(bvh, tris, ray, hit, obs);
        case BvhTraversal::Stackless:
            return intersect_closest_stackless(bvh, tris, ray, hit, obs);
        case BvhTraversal::Stack:
            break;
    }
    return intersect_closest(bvh, tris, ray, hit, obs);
}

inline bool intersect_closest(BvhTraversal t, const Bvh& bvh, const Triangle* tris, const Ray& ray,
                              Hit& hit) {
    NullObserver obs;
    return intersect_closest(t, bvh, tris, ray, hit, obs);
}

// Any hit in [ray.tmin, ray.tmax] with the chosen traversal.
template <class Observer>
bool intersect_any(BvhTraversal t, const Bvh& bvh, const Triangle* tris, const Ray& ray,
                   Observer& obs) {
    switch (t) {
        case BvhTraversal::StackAxis:
            return intersect_any_stack_axis(bvh, tris, ray, obs);
        case BvhTraversal::Stackless:
            return intersect_any_stackless(bvh, tris, ray, obs);
        case BvhTraversal::Stack:
            break;
    }
    return intersect_any(bvh, tris, ray, obs);
}

}  // namespace accelscope
