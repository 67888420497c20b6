#pragma once
// Names of the step events and visit states (docs/algorithms.md section 9), as `accelscope trace`
// prints them and JSON reports carry them; the traversal stepper shows the same words.
#include "core/observer/events.h"

namespace accelscope {

// "node_enter", "box_test", "prim_test", "stack_push", "stack_pop", "leaf_visit",
// "interval_change", "kd_case", "node_removed", "candidate_popped", "node_inserted", "refit",
// "tree_cost", "leaf_added", "wide_lanes".
const char* event_type_name(EventType t);

// The HDW11 state names of docs/algorithms.md section 7: "fromParent", "fromSibling", "fromChild",
// plus "fromStack" (a popped node of a stack traversal) and "root".
const char* visit_state_name(VisitState s);

}  // namespace accelscope
