#include "core/bvh/insertion/optimize_insertion.h"

#include <bit>
#include <cmath>

#include "core/bvh/insertion/optimize_insertion_parallel.h"

namespace accelscope {

InsertionOptLog optimize_insertion(DynamicBvh& t, const InsertionOptParams& p, const SahCost& c,
                                   const JobControl& job) {
    if (p.parallel_round > 0) return optimize_insertion_parallel(t, p, c, job);
    NullObserver obs;
    return optimize_insertion(t, p, c, obs, job);
}

bool replay_insertion_events(DynamicBvh& t, std::span<const Event> events) {
    NullObserver obs;
    DynRemoval pending{};
    int next = 2;  // detached children of the last removal still to insert
    for (const Event& e : events) {
        if (e.type == EventType::NodeRemoved) {
            const uint32_t n = e.node;
            if (next != 2 || n >= t.nodes.size() || n == t.root || t.nodes[n].is_leaf())
                return false;
            pending = t.remove(n, obs);
            next = 0;
        } else if (e.type == EventType::NodeInserted) {
            const uint32_t f = e.node, y = std::bit_cast<uint32_t>(e.a);
            if (next >= 2 || f != pending.freed[next] || y >= t.nodes.size()) return false;
            t.insert(pending.detached[next], y, f, obs);
            ++next;
        }
    }
    return next == 2;
}

}  // namespace accelscope
