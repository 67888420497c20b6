#pragma once
// The stepper's explanation of a step: what the traversal does at this event and why, in words
// taken from the algorithm's definition (ALGORITHMS.md sections 2, 3 and 7; HDW11 section 3 for
// the stack-less states), so a teacher can put the stepper on a projector and read along.
#include <string>
#include <string_view>

#include "core/observer/events.h"

namespace accelscope {

// `traversal` is the traversal's name as the CLI and the stepper list it ("stack", "stack-axis",
// "stackless", a kd-tree or grid traversal name); unknown names get the generic text.
std::string explain_event(std::string_view traversal, const Event& e);

// The Havran TA_B^rec case in words (N1..N5, P1..P5, Z): which children the ray segment visits.
const char* kd_case_name(KdCase c);
std::string explain_kd_case(KdCase c);

}  // namespace accelscope
