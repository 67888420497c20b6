#include "core/stepper/trace_replay.h"

#include <algorithm>

namespace accelscope {

namespace {

void add_once(std::vector<uint32_t>& list, uint32_t node) {
    if (std::find(list.begin(), list.end(), node) == list.end()) list.push_back(node);
}

void apply(TraceState& s, const Event& e) {
    switch (e.type) {
        case EventType::NodeEnter:
            s.current = e.node;
            s.state = static_cast<VisitState>(e.state);
            s.has_case = false;
            ++s.steps;
            break;
        case EventType::BoxTest:
            ++s.box_tests;
            add_once(e.flag ? s.visited : s.culled, e.node);
            break;
        case EventType::PrimTest:
            ++s.prim_tests;
            // The traversals report hit = "closer than the closest so far" (leaf_test.h).
            if (e.flag) {
                s.hit_prim = e.node;
                s.hit_t = e.a;
            }
            break;
        case EventType::StackPush:
            s.stack.push_back({e.node, e.a});
            break;
        case EventType::StackPop:
            if (!s.stack.empty()) s.stack.pop_back();
            break;
        case EventType::LeafVisit:
            ++s.leaves;
            s.last_leaf = e.node;
            break;
        case EventType::IntervalChange:
            s.t_min = e.a;
            s.t_max = e.b;
            break;
        case EventType::KdCaseTaken:
            s.has_case = true;
            s.kd_case = static_cast<KdCase>(e.state);
            break;
        default:
            break;  // build and optimisation events do not occur in traversals
    }
}

template <class Pred>
size_t next_position(std::span<const Event> events, size_t from, Pred pred) {
    for (size_t i = from; i < events.size(); ++i)
        if (pred(events[i])) return i + 1;
    return events.size();
}

}  // namespace

TraceState replay_trace(std::span<const Event> events, size_t count, const Ray& ray) {
    TraceState s;
    s.t_min = ray.tmin;
    s.t_max = ray.tmax;
    count = std::min(count, events.size());
    for (size_t i = 0; i < count; ++i) apply(s, events[i]);
    s.applied = count;
    return s;
}

size_t next_leaf_position(std::span<const Event> events, size_t from) {
    return next_position(events, from,
                         [](const Event& e) { return e.type == EventType::LeafVisit; });
}

size_t next_hit_position(std::span<const Event> events, size_t from) {
    return next_position(events, from,
                         [](const Event& e) { return e.type == EventType::PrimTest && e.flag; });
}

size_t next_step_position(std::span<const Event> events, size_t from) {
    return next_position(events, from,
                         [](const Event& e) { return e.type == EventType::NodeEnter; });
}

}  // namespace accelscope
