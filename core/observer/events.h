#pragma once
// The step events of docs/algorithms.md section 9, shared by every traversal, builder and
// optimiser. Algorithms take an observer as a template parameter and call the hooks below; the
// NullObserver (all hooks empty, inlined) compiles away in the fast path. Counters, heatmaps, the
// traversal stepper and the optimisation replay are all derived from these same calls.
#include <cstdint>

namespace accelscope {

// How the current node was reached (stack-less traversal, HDW11; docs/algorithms.md section 7).
// Stack traversals report FromParent for a child descent and FromStack for a popped node.
enum class VisitState : uint8_t { FromParent, FromSibling, FromChild, FromStack, Root };

// Kd-tree TA_B^rec entry/exit classification (Havran 2000): N1..N5, P1..P5, Z.
enum class KdCase : uint8_t { N1, N2, N3, N4, N5, P1, P2, P3, P4, P5, Z };

enum class EventType : uint8_t {
    NodeEnter,        // node, state
    BoxTest,          // node, a = t_enter, b = t_exit, flag = hit
    PrimTest,         // node = primitive id, a = t (when hit), flag = hit
    StackPush,        // node, a = entry distance, state = stack size after the push
    StackPop,         // node, a = entry distance, state = stack size after the pop
    LeafVisit,        // node
    IntervalChange,   // a = t_min, b = t_max
    KdCaseTaken,      // node, state = KdCase
    NodeRemoved,      // node (BHH13 removal)
    CandidatePopped,  // node, a = induced cost (branch and bound)
    NodeInserted,     // node = new parent, a = bit_cast<float>(sibling it was inserted beside)
    Refit,            // node
    TreeCost,         // a = whole-tree SAH cost
    LeafAdded,        // node = new leaf, a = bit_cast<float>(primitive) (BHH15 insertion begins)
    WideLanes,        // node = wide node, flag = lanes hit, state and a: core/observer/wide_lanes.h
};

// One recorded event: 16 bytes, so a recorder can hold millions.
struct Event {
    EventType type;
    uint8_t flag = 0;
    uint16_t state = 0;  // VisitState / KdCase for the event types that carry one
    uint32_t node = 0;
    float a = 0.0f, b = 0.0f;
};
static_assert(sizeof(Event) == 16);

struct WideLanes;  // core/observer/wide_lanes.h

// Base with every hook empty: observers derive from it and override (hide) only what they need.
// Hooks are non-virtual; algorithms are templates on the concrete observer type.
struct NullObserver {
    static constexpr bool kEnabled = false;
    void node_enter(uint32_t /*node*/, VisitState /*state*/) {}
    void box_test(uint32_t /*node*/, float /*t_enter*/, float /*t_exit*/, bool /*hit*/) {}
    void prim_test(uint32_t /*prim*/, bool /*hit*/, float /*t*/) {}
    void stack_push(uint32_t /*node*/, float /*t_enter*/, uint32_t /*size*/) {}
    void stack_pop(uint32_t /*node*/, float /*t_enter*/, uint32_t /*size*/) {}
    void leaf_visit(uint32_t /*node*/) {}
    void interval_change(float /*tmin*/, float /*tmax*/) {}
    void kd_case(uint32_t /*node*/, KdCase /*c*/) {}
    void node_removed(uint32_t /*node*/) {}
    void candidate_popped(uint32_t /*node*/, float /*induced_cost*/) {}
    void node_inserted(uint32_t /*new_parent*/, uint32_t /*sibling*/) {}
    void refit(uint32_t /*node*/) {}
    void tree_cost(float /*cost*/) {}
    void leaf_added(uint32_t /*leaf*/, uint32_t /*prim*/) {}
    // A wide BVH node's W child boxes tested in one step (core/observer/wide_lanes.h).
    void wide_lanes(uint32_t /*node*/, const WideLanes& /*lanes*/) {}
};

// Counts what the heatmaps and per-ray statistics show. "Steps" are node visits (NodeEnter).
struct CountingObserver : NullObserver {
    static constexpr bool kEnabled = true;
    uint64_t box_tests = 0, prim_tests = 0, steps = 0, leaves = 0;
    void node_enter(uint32_t, VisitState) { ++steps; }
    void box_test(uint32_t, float, float, bool) { ++box_tests; }
    void prim_test(uint32_t, bool, float) { ++prim_tests; }
    void leaf_visit(uint32_t) { ++leaves; }
    void reset() { *this = CountingObserver{}; }
};

}  // namespace accelscope
