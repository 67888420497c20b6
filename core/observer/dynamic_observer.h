#pragma once
// Any observer behind one type: the traversal table's observed entry points take an
// ObserverRef, so the stepper, `trace` and the tests can pass the observer they have
// (docs/algorithms.md section 9). Virtual calls per event: for recordings, not for timing.
#include "core/observer/events.h"

namespace accelscope {

struct DynamicObserver {
    virtual ~DynamicObserver() = default;
    virtual void node_enter(uint32_t, VisitState) {}
    virtual void box_test(uint32_t, float, float, bool) {}
    virtual void prim_test(uint32_t, bool, float) {}
    virtual void stack_push(uint32_t, float, uint32_t) {}
    virtual void stack_pop(uint32_t, float, uint32_t) {}
    virtual void leaf_visit(uint32_t) {}
    virtual void interval_change(float, float) {}
    virtual void kd_case(uint32_t, KdCase) {}
    virtual void wide_lanes(uint32_t, const WideLanes&) {}
};

// The traversal events of observer O, forwarded.
template <class O>
struct DynamicObserverOf final : DynamicObserver {
    O& o;
    explicit DynamicObserverOf(O& obs) : o(obs) {}
    void node_enter(uint32_t n, VisitState s) override { o.node_enter(n, s); }
    void box_test(uint32_t n, float a, float b, bool hit) override { o.box_test(n, a, b, hit); }
    void prim_test(uint32_t p, bool hit, float t) override { o.prim_test(p, hit, t); }
    void stack_push(uint32_t n, float t, uint32_t s) override { o.stack_push(n, t, s); }
    void stack_pop(uint32_t n, float t, uint32_t s) override { o.stack_pop(n, t, s); }
    void leaf_visit(uint32_t n) override { o.leaf_visit(n); }
    void interval_change(float a, float b) override { o.interval_change(a, b); }
    void kd_case(uint32_t n, KdCase c) override { o.kd_case(n, c); }
    void wide_lanes(uint32_t n, const WideLanes& w) override { o.wide_lanes(n, w); }
};

// What the traversal templates see: an enabled observer that forwards to a DynamicObserver.
struct ObserverRef : NullObserver {
    static constexpr bool kEnabled = true;
    DynamicObserver* to;
    void node_enter(uint32_t n, VisitState s) { to->node_enter(n, s); }
    void box_test(uint32_t n, float a, float b, bool hit) { to->box_test(n, a, b, hit); }
    void prim_test(uint32_t p, bool hit, float t) { to->prim_test(p, hit, t); }
    void stack_push(uint32_t n, float t, uint32_t s) { to->stack_push(n, t, s); }
    void stack_pop(uint32_t n, float t, uint32_t s) { to->stack_pop(n, t, s); }
    void leaf_visit(uint32_t n) { to->leaf_visit(n); }
    void interval_change(float a, float b) { to->interval_change(a, b); }
    void kd_case(uint32_t n, KdCase c) { to->kd_case(n, c); }
    void wide_lanes(uint32_t n, const WideLanes& w) { to->wide_lanes(n, w); }
};

}  // namespace accelscope
