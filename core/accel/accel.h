#pragma once
// One built acceleration structure of any kind (BVH, kd-tree, uniform grid), shared read-only, and
// the closest-hit / any-hit dispatch over the unified traversal names (core/accel/traversal.h).
// The renderer, `bench` and `trace` call these, so a structure or traversal added here shows up in
// all of them.
#include <memory>

#include "core/accel/traversal.h"
#include "core/bvh/bvh.h"
#include "core/grid/grid.h"
#include "core/grid/grid_traverse.h"
#include "core/kdtree/kd_node.h"

namespace accelscope {

struct Accel {
    StructureKind kind = StructureKind::Bvh;
    std::shared_ptr<const Bvh> bvh;    // kind == Bvh
    std::shared_ptr<const KdTree> kd;  // kind == Kdtree
    std::shared_ptr<const Grid> grid;  // kind == Grid

    bool empty() const {
        switch (kind) {
            case StructureKind::Bvh:
                return !bvh || bvh->empty();
            case StructureKind::Kdtree:
                return !kd || kd->nodes.empty();
            case StructureKind::Grid:
                return !grid || grid->empty();
        }
        return true;
    }
    // A view of a BVH the caller keeps alive (no ownership taken).
    static Accel borrow(const Bvh& b) {
        return Accel{
            StructureKind::Bvh, std::shared_ptr<const Bvh>(std::shared_ptr<void>(), &b), {}, {}};
    }
};

namespace detail {
// Each thread's grid mailbox (grid_traverse.h): a per-primitive stamp, so one per thread.
inline GridMailbox& thread_mailbox() {
    thread_local GridMailbox mailbox;
    return mailbox;
}
}  // namespace detail

// Closest hit with traversal t. A traversal of another structure kind than a's is replaced by a's
// default traversal (callers check with structure_of(t) == a.kind to report the mismatch).
template <class Observer>
bool intersect_closest(const Accel& a, Traversal t, const Triangle* tris, const Ray& ray, Hit& hit,
                       Observer& obs) {
    switch (a.kind) {
        case StructureKind::Bvh:
            return intersect_closest(bvh_traversal(t).value_or(BvhTraversal::Stack), *a.bvh, tris,
                                     ray, hit, obs);
        case StructureKind::Kdtree:
            return intersect_closest(kd_traversal(t).value_or(KdTraversal::Recursive), *a.kd, tris,
                                     ray, hit, obs);
        case StructureKind::Grid:
            return intersect_closest_grid(*a.grid, tris, ray, hit, detail::thread_mailbox(), obs);
    }
    return false;
}

inline bool intersect_closest(const Accel& a, Traversal t, const Triangle* tris, const Ray& ray,
                              Hit& hit) {
    NullObserver obs;
    return intersect_closest(a, t, tris, ray, hit, obs);
}

template <class Observer>
bool intersect_any(const Accel& a, Traversal t, const Triangle* tris, const Ray& ray,
                   Observer& obs) {
    switch (a.kind) {
        case StructureKind::Bvh:
            return intersect_any(bvh_traversal(t).value_or(BvhTraversal::Stack), *a.bvh, tris, ray,
                                 obs);
        case StructureKind::Kdtree:
            return intersect_any(kd_traversal(t).value_or(KdTraversal::Recursive), *a.kd, tris, ray,
                                 obs);
        case StructureKind::Grid:
            return intersect_any_grid(*a.grid, tris, ray, detail::thread_mailbox(), obs);
    }
    return false;
}

}  // namespace accelscope
