#include "core/observer/event_names.h"

namespace accelscope {

const char* event_type_name(EventType t) {
    switch (t) {
        case EventType::NodeEnter:
            return "node_enter";
        case EventType::BoxTest:
            return "box_test";
        case EventType::PrimTest:
            return "prim_test";
        case EventType::StackPush:
            return "stack_push";
        case EventType::StackPop:
            return "stack_pop";
        case EventType::LeafVisit:
            return "leaf_visit";
        case EventType::IntervalChange:
            return "interval_change";
        case EventType::KdCaseTaken:
            return "kd_case";
        case EventType::NodeRemoved:
            return "node_removed";
        case EventType::CandidatePopped:
            return "candidate_popped";
        case EventType::NodeInserted:
            return "node_inserted";
        case EventType::Refit:
            return "refit";
        case EventType::TreeCost:
            return "tree_cost";
        case EventType::LeafAdded:
            return "leaf_added";
        case EventType::WideLanes:
            return "wide_lanes";
    }
    return "unknown";
}

const char* visit_state_name(VisitState s) {
    switch (s) {
        case VisitState::FromParent:
            return "fromParent";
        case VisitState::FromSibling:
            return "fromSibling";
        case VisitState::FromChild:
            return "fromChild";
        case VisitState::FromStack:
            return "fromStack";
        case VisitState::Root:
            return "root";
    }
    return "unknown";
}

}  // namespace accelscope
