#pragma once
// Records every event into a flat vector for replay (the stepper, the optimisation replay).
#include <bit>
#include <vector>

#include "core/observer/events.h"
#include "core/observer/wide_lanes.h"

namespace accelscope {

struct EventRecorder : NullObserver {
    static constexpr bool kEnabled = true;
    std::vector<Event> events;

    void push(EventType type, uint32_t node, float a = 0.0f, float b = 0.0f, uint8_t flag = 0,
              uint16_t state = 0) {
        events.push_back(Event{type, flag, state, node, a, b});
    }
    void node_enter(uint32_t n, VisitState s) {
        push(EventType::NodeEnter, n, 0, 0, 0, static_cast<uint16_t>(s));
    }
    void box_test(uint32_t n, float t0, float t1, bool hit) {
        push(EventType::BoxTest, n, t0, t1, hit);
    }
    void prim_test(uint32_t p, bool hit, float t) { push(EventType::PrimTest, p, t, 0, hit); }
    void stack_push(uint32_t n, float t, uint32_t size) {
        push(EventType::StackPush, n, t, 0, 0, static_cast<uint16_t>(size));
    }
    void stack_pop(uint32_t n, float t, uint32_t size) {
        push(EventType::StackPop, n, t, 0, 0, static_cast<uint16_t>(size));
    }
    void leaf_visit(uint32_t n) { push(EventType::LeafVisit, n); }
    void interval_change(float t0, float t1) { push(EventType::IntervalChange, 0, t0, t1); }
    void kd_case(uint32_t n, KdCase c) {
        push(EventType::KdCaseTaken, n, 0, 0, 0, static_cast<uint16_t>(c));
    }
    void node_removed(uint32_t n) { push(EventType::NodeRemoved, n); }
    void candidate_popped(uint32_t n, float induced) {
        push(EventType::CandidatePopped, n, induced);
    }
    void node_inserted(uint32_t parent, uint32_t sibling) {
        // The sibling id travels bit-exact in the float slot.
        push(EventType::NodeInserted, parent, std::bit_cast<float>(sibling));
    }
    void refit(uint32_t n) { push(EventType::Refit, n); }
    void tree_cost(float c) { push(EventType::TreeCost, 0, c); }
    void leaf_added(uint32_t leaf, uint32_t prim) {
        push(EventType::LeafAdded, leaf, std::bit_cast<float>(prim));
    }
    void wide_lanes(uint32_t node, const WideLanes& w) {
        events.push_back(wide_lanes_event(node, w));
    }
};

}  // namespace accelscope
