#pragma once
// The any-hit test of a leaf's primitives, shared by the BVH and kd-tree leaves: ids in leaf
// order, each test reported to the observer, stopping at the first hit in [tmin, tmax].
#include <cstdint>

#include "core/geometry/triangle.h"
#include "core/observer/events.h"

namespace accelscope::detail {

template <class Observer>
inline bool test_prims_any(const uint32_t* ids, uint32_t n, const Triangle* tris,
                           const WatertightRay& wr, float tmin, float tmax, Observer& obs) {
    for (uint32_t i = 0; i < n; ++i) {
        TriangleHit th;
        const bool h = intersect_triangle(wr, tris[ids[i]], tmin, tmax, th);
        obs.prim_test(ids[i], h, h ? th.t : 0.0f);
        if (h) return true;
    }
    return false;
}

}  // namespace accelscope::detail
