#pragma once
// Replay of one ray's recorded traversal events for the traversal stepper (docs/algorithms.md
// section 9, "Traversal stepper"): the state after the first k events, recomputed from the start,
// for any traversal of any kind that reports through the shared observer.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry/ray.h"
#include "core/observer/events.h"
#include "core/observer/wide_lanes.h"

namespace accelscope {

struct StackEntry {
    uint32_t node = kInvalidId;
    float t = 0.0f;  // the entry distance the traversal pushed with it
    friend bool operator==(const StackEntry&, const StackEntry&) = default;
};

// A box test of the node being visited: its child, entry and exit distance, hit or missed.
struct BoxSeen {
    uint32_t node = kInvalidId;
    float t_enter = 0.0f, t_exit = 0.0f;
    bool hit = false;
    friend bool operator==(const BoxSeen&, const BoxSeen&) = default;
};

// A wide BVH node's lanes, tested at once (docs/algorithms.md section 7.1): which lanes hit, the
// visit order chosen, and per lane the child and its box test.
struct WideStep {
    uint32_t node = kInvalidId;
    WideLanes lanes;
    BoxSeen lane[WideLanes::kMaxWidth];  // lanes not in lanes.used stay empty
    friend bool operator==(const WideStep&, const WideStep&) = default;
};

// Where the traversal stands after `applied` events.
struct TraceState {
    size_t applied = 0;             // events replayed (0 = before the first)
    uint32_t current = kInvalidId;  // the node (or kd node, grid cell) last entered
    VisitState state = VisitState::Root;
    bool has_case = false;  // kd TA_B^rec: the entry/exit case of the last inner node
    KdCase kd_case = KdCase::Z;
    std::vector<StackEntry> stack;     // stack traversals: contents, bottom first
    float t_min = 0.0f, t_max = 0.0f;  // the ray interval still searched
    uint32_t hit_prim = kInvalidId;    // closest hit so far (kInvalidId: none)
    float hit_t = 0.0f;
    uint64_t box_tests = 0, prim_tests = 0, steps = 0, leaves = 0;
    // Nodes whose box test hit (visited) and missed (culled), in first-seen order, without repeats.
    std::vector<uint32_t> visited, culled;
    uint32_t last_leaf = kInvalidId;  // the leaf (or cell) whose primitives were tested last
    std::vector<BoxSeen> node_boxes;  // the box tests since the current node was entered
    // Wide BVHs: the current node's lanes once its wide_lanes event is applied, until the next
    // node is entered (wide == false: none).
    bool wide = false;
    WideStep wide_step;
    friend bool operator==(const TraceState&, const TraceState&) = default;
};

// The state after the first `count` events (clamped to the stream's length) of a traversal of
// `ray` (its [tmin, tmax] is the starting interval). A pure function of the event prefix (never
// patched), so stepping back and forward returns to identical states by construction.
TraceState replay_trace(std::span<const Event> events, size_t count, const Ray& ray);

// Event-stream positions the stepper jumps to. Each returns the count of events to apply so that
// the wanted event is the last one applied; events.size() when there is none after `from`.
size_t next_leaf_position(std::span<const Event> events, size_t from);  // next LeafVisit
size_t next_hit_position(std::span<const Event> events, size_t from);   // next PrimTest that hit
size_t next_step_position(std::span<const Event> events, size_t from);  // next NodeEnter

}  // namespace accelscope
