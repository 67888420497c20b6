#pragma once
// The wide BVH's reference traversal (docs/algorithms.md section 7): one ray, the children's
// boxes tested lane by lane with the scalar slab test, hit children visited nearest first
// (wide_order.h), the farther pushed with their entry distance and culled on pop. The SIMD
// kernels (core/wide/simd/) do exactly these tests in this order; this one serves the observers
// (counters, the stepper) and machines without the ISA.
#include "core/bvh/traverse/traverse_stack.h"
#include "core/geometry/triangle.h"
#include "core/observer/events.h"
#include "core/observer/wide_lanes.h"
#include "core/wide/wide_bvh.h"
#include "core/wide/wide_order.h"

namespace accelscope {

namespace detail {

template <int W, class Observer>
uint32_t observed_id(const WideBvh<W>& b, uint32_t ref) {
    if constexpr (Observer::kEnabled) return wide_node_id(b, ref);
    return 0;
}

template <int W>
inline bool lane_box(const WideNode<W>& n, int l, const RayBoxPrecomp& rb, float tmin, float tmax,
                     float& t0, float& t1) {
    const Aabb box = wide_lane_box(n, l);
    return intersect_box(rb, box.min, box.max, tmin, tmax, t0, t1);
}

// The lanes of node n holding a child, for the observers' wide_lanes event.
template <int W>
WideLanes lanes_tested(const WideNode<W>& n) {
    WideLanes w;
    w.width = uint8_t(W);
    for (int l = 0; l < W; ++l)
        if (n.child[l] != kWideEmpty) w.used |= uint8_t(1u << l);
    return w;
}

}  // namespace detail

// Closest hit in [ray.tmin, min(ray.tmax, hit.t)]; `hit` may carry an earlier hit to beat.
template <int W, class Observer = NullObserver>
bool intersect_closest_wide(const WideBvh<W>& b, const Triangle* tris, const Ray& ray, Hit& hit,
                            Observer& obs) {
    if (b.empty()) return false;
    const RayBoxPrecomp rb(ray);
    const WatertightRay wr(ray);
    if (ray.tmax < hit.t) hit.t = ray.tmax;
    const float hit_t_in = hit.t;
    const uint32_t prim_in = hit.prim;
    struct Entry {
        uint32_t ref;
        float t;
    };
    Entry stack[wide_order::kStackSize<W>];
    int sp = 0;
    uint32_t ref = 0;
    VisitState state = VisitState::Root;
    for (;;) {
        obs.node_enter(detail::observed_id<W, Observer>(b, ref), state);
        if (!wide_is_leaf(ref)) {
            const WideNode<W>& n = b.nodes[ref];
            const float cull = cull_distance(hit.t);
            uint32_t keys[W];
            float t_entry[W];
            int count = 0;
            for (int l = 0; l < W; ++l) {
                if (n.child[l] == kWideEmpty) continue;
                float t0, t1;
                const bool h = detail::lane_box(n, l, rb, ray.tmin, cull, t0, t1);
                obs.box_test(detail::observed_id<W, Observer>(b, n.child[l]), t0, t1, h);
                t_entry[l] = t0;
                if (h) keys[count++] = wide_order::key(t0, uint32_t(l), W - 1);
            }
            if (count > 1) wide_order::sort(keys, count);
            if constexpr (Observer::kEnabled) {
                WideLanes w = detail::lanes_tested(n);
                w.by_distance = true;
                for (int i = 0; i < count; ++i) {
                    w.order[i] = uint8_t(keys[i] & (W - 1));
                    w.hit |= uint8_t(1u << w.order[i]);
                }
                obs.wide_lanes(wide_node_id(b, ref), w);
            }
            if (count > 0) {
                for (int i = count - 1; i > 0; --i) {
                    const uint32_t l = keys[i] & (W - 1);
                    stack[sp++] = {n.child[l], t_entry[l]};
                    obs.stack_push(detail::observed_id<W, Observer>(b, n.child[l]), t_entry[l],
                                   uint32_t(sp));
                }
                ref = n.child[keys[0] & (W - 1)];
                state = VisitState::FromParent;
                continue;
            }
        } else {
            obs.leaf_visit(detail::observed_id<W, Observer>(b, ref));
            for_each_leaf_prim(b, ref, [&](uint32_t prim) {
                TriangleHit th;
                const bool h = intersect_triangle(wr, tris[prim], ray.tmin, hit.t, th) &&
                               closer(th.t, prim, hit);
                obs.prim_test(prim, h, h ? th.t : 0.0f);
                if (h) {
                    hit = Hit{th.t, th.u, th.v, prim};
                    if constexpr (Observer::kEnabled) obs.interval_change(ray.tmin, hit.t);
                }
                return false;
            });
        }
        bool found = false;
        while (sp > 0) {
            const Entry e = stack[--sp];
            obs.stack_pop(detail::observed_id<W, Observer>(b, e.ref), e.t, uint32_t(sp));
            if (e.t <= cull_distance(hit.t)) {
                ref = e.ref;
                state = VisitState::FromStack;
                found = true;
                break;
            }
        }
        if (!found) break;
    }
    return hit.t != hit_t_in || hit.prim != prim_in;
}

// Any hit in [ray.tmin, ray.tmax]: hit children visited in lane order, no sorting.
template <int W, class Observer = NullObserver>
bool intersect_any_wide(const WideBvh<W>& b, const Triangle* tris, const Ray& ray, Observer& obs) {
    if (b.empty()) return false;
    const RayBoxPrecomp rb(ray);
    const WatertightRay wr(ray);
    uint32_t stack[wide_order::kStackSize<W>];
    int sp = 0;
    uint32_t ref = 0;
    VisitState state = VisitState::Root;
    for (;;) {
        obs.node_enter(detail::observed_id<W, Observer>(b, ref), state);
        if (!wide_is_leaf(ref)) {
            const WideNode<W>& n = b.nodes[ref];
            int lanes[W];
            int count = 0;
            for (int l = 0; l < W; ++l) {
                if (n.child[l] == kWideEmpty) continue;
                float t0, t1;
                const bool h = detail::lane_box(n, l, rb, ray.tmin, ray.tmax, t0, t1);
                obs.box_test(detail::observed_id<W, Observer>(b, n.child[l]), t0, t1, h);
                if (h) lanes[count++] = l;
            }
            if constexpr (Observer::kEnabled) {
                WideLanes w = detail::lanes_tested(n);
                for (int i = 0; i < count; ++i) {
                    w.order[i] = uint8_t(lanes[i]);
                    w.hit |= uint8_t(1u << lanes[i]);
                }
                obs.wide_lanes(wide_node_id(b, ref), w);
            }
            if (count > 0) {
                // The lowest hit lane is visited first, the others pushed so they pop in order.
                for (int i = count - 1; i > 0; --i) {
                    stack[sp++] = n.child[lanes[i]];
                    obs.stack_push(detail::observed_id<W, Observer>(b, n.child[lanes[i]]), 0.0f,
                                   uint32_t(sp));
                }
                ref = n.child[lanes[0]];
                state = VisitState::FromParent;
                continue;
            }
        } else {
            obs.leaf_visit(detail::observed_id<W, Observer>(b, ref));
            const bool hit = for_each_leaf_prim(b, ref, [&](uint32_t prim) {
                TriangleHit th;
                const bool h = intersect_triangle(wr, tris[prim], ray.tmin, ray.tmax, th);
                obs.prim_test(prim, h, h ? th.t : 0.0f);
                return h;
            });
            if (hit) return true;
        }
        if (sp == 0) return false;
        ref = stack[--sp];
        obs.stack_pop(detail::observed_id<W, Observer>(b, ref), 0.0f, uint32_t(sp));
        state = VisitState::FromStack;
    }
}

// The traversal table's entries (core/accel/traversals.cpp).
template <int W>
struct WideTraversal {
    using Structure = WideBvh<W>;
    template <class O>
    static bool closest(const Structure& b, const Triangle* t, const Ray& r, Hit& h, O& o) {
        return intersect_closest_wide<W>(b, t, r, h, o);
    }
    template <class O>
    static bool any(const Structure& b, const Triangle* t, const Ray& r, O& o) {
        return intersect_any_wide<W>(b, t, r, o);
    }
};

}  // namespace accelscope
