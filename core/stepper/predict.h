#pragma once
// Predict mode (issue 19): the decisions of a recorded traversal or replay, asked before they are
// shown. A question is made from what the stepper knows before the deciding event (the state
// replayed to there) and the right answer is that recorded event, so every traversal and both
// replays are covered by the same code. Decisions: a stack traversal's next node (which child
// first, what is popped), what it pushes, a stack-less traversal's next state (HDW11: fromParent,
// fromSibling, fromChild), TA_B^rec's case at a kd node, and where BHH13 / BHH15 inserts a node.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/accel/traversals.h"
#include "core/geometry/ray.h"
#include "core/observer/events.h"

namespace accelscope {

struct PredictQuestion {
    size_t answer_event = 0;  // the deciding event: asked with the events before it applied
    std::string question;
    std::vector<std::string> choices;
    size_t correct = 0;  // index into choices: the recorded event
};

// The first decision whose deciding event is at or after `position` in a traversal's stream, or
// nothing when none is left.
std::optional<PredictQuestion> next_traversal_decision(std::span<const Event> events,
                                                       size_t position, Traversal traversal,
                                                       const Ray& ray);
// The same for a BHH13 / BHH15 replay's stream: where the next node is inserted (beside which of
// the candidates its search popped).
std::optional<PredictQuestion> next_replay_decision(std::span<const Event> events, size_t position);

}  // namespace accelscope
