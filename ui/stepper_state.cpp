#include "ui/stepper_state.h"

#include <algorithm>

namespace accelscope {

size_t StepperState::end_position() const {
    if (!a) return 0;
    if (!side_by_side || !b) return a->events.size();
    return std::max(comparison.tests_a, comparison.tests_b);
}

size_t stepper_events_a(const StepperState& s) {
    if (!s.a) return 0;
    return s.side_by_side && s.b ? lockstep_position(s.a->events, s.position) : s.position;
}

size_t stepper_events_b(const StepperState& s) {
    if (!s.b || !s.side_by_side) return 0;
    return lockstep_position(s.b->events, s.position);
}

void stepper_move(StepperState& s, StepperMove move) {
    if (!s.a) return;
    const size_t end = s.end_position();
    const bool lockstep = s.side_by_side && s.b;
    // Leaf / hit jumps search traversal a's events; side by side the found event is turned into
    // the lockstep position (tests applied) that includes it.
    const auto jump = [&](size_t events) {
        return lockstep ? std::min(end, tests_applied(s.a->events, events)) : events;
    };
    switch (move) {
        case StepperMove::Start:
            s.position = 0;
            break;
        case StepperMove::Back:
            s.position = s.position > 0 ? s.position - 1 : 0;
            break;
        case StepperMove::Forward:
            s.position = std::min(end, s.position + 1);
            break;
        case StepperMove::NextLeaf:
            s.position = jump(next_leaf_position(s.a->events, stepper_events_a(s)));
            break;
        case StepperMove::NextHit:
            s.position = jump(next_hit_position(s.a->events, stepper_events_a(s)));
            break;
        case StepperMove::End:
            s.position = end;
            break;
    }
    if (move != StepperMove::Forward) s.playing = false;
}

}  // namespace accelscope
