#include "core/stepper/step_explanation.h"

#include <cstdio>

#include "core/observer/event_names.h"

namespace accelscope {

namespace {

std::string num(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", double(v));
    return buf;
}

// The kd-tree and grid traversals (ALGORITHMS.md sections 2 and 3; their events in
// core/kdtree/kd_traverse_*.h and core/grid/grid_traverse.h).
std::string explain_other_enter(std::string_view traversal, VisitState s) {
    if (traversal == "dda")
        return s == VisitState::Root
                   ? "The ray enters the grid's box: locate the cell holding the entry point."
                   : "3D-DDA step (Amanatides & Woo): into the neighbour cell across the face the "
                     "ray "
                     "leaves through first. Test the cell's triangles, skipping any the mailbox "
                     "says "
                     "this ray has tested already; a hit inside this cell ends the walk, a hit "
                     "beyond "
                     "its exit may still be beaten by a later cell.";
    if (s == VisitState::Root) {
        if (traversal == "sequential")
            return "Point location (Kaplan): descend from the root to the leaf containing the "
                   "current "
                   "point of the ray, choosing at each node the side of the split plane it lies "
                   "on.";
        if (traversal == "restart")
            return "kd-restart (Foley & Sugerman): start again at the root with t_min moved to the "
                   "exit of the last leaf; no stack is kept.";
        if (traversal == "push-down")
            return "kd-push-down: restart from the deepest node whose voxel contained the whole "
                   "remaining segment, not from the root.";
        return "Start at the root: clip the ray to the scene box, giving [t_entry, t_exit].";
    }
    if (s == VisitState::FromSibling && traversal == "ropes")
        return "Followed the exit face's rope to the neighbour node; descend from it to the leaf "
               "that "
               "contains the exit point.";
    if (s == VisitState::FromStack)
        return "Popped the far child with its exit point: the near part of the segment produced no "
               "closer hit, so the far part is searched now.";
    return "Descend to the child on the ray's side of the split plane (the near child first when "
           "the segment crosses the plane).";
}

std::string explain_enter(std::string_view traversal, VisitState s) {
    const bool stackless = traversal == "stackless";
    const bool axis = traversal == "stack-axis";
    const bool bvh = stackless || axis || traversal == "stack";
    if (!bvh) return explain_other_enter(traversal, s);
    switch (s) {
        case VisitState::Root:
            return "Start at the root: test the ray against the root's box. If it misses, the ray "
                   "misses everything in the structure and the traversal ends.";
        case VisitState::FromParent:
            if (stackless)
                return "fromParent: reached from the parent as its near child (near = the child "
                       "on the side the ray direction points to along the parent's split axis). "
                       "Test this box, culled by the closest hit. Miss, or a leaf once its "
                       "primitives are tested: go to the sibling (fromSibling). Inner node hit: "
                       "descend to its near child (fromParent).";
            if (axis)
                return "Visited as the near child (by the ray direction's sign on the parent's "
                       "split axis). Test this box, culled by the closest hit. Inner node hit: "
                       "push the far child and visit the near one. Leaf hit: test its "
                       "primitives. Miss or leaf done: pop the next node from the stack.";
            return "Descended to the nearer of the parent's hit children (ordered by entry "
                   "distance; its box was tested at the parent). Inner node: test both child "
                   "boxes, visit the nearer hit one, push the farther. Leaf: test its "
                   "primitives, then pop.";
        case VisitState::FromSibling:
            return "fromSibling: reached from the near sibling, whose whole subtree is finished. "
                   "Test this box, culled by the closest hit (which may have shrunk in the "
                   "sibling's subtree). Miss, or a leaf once tested: go up to the parent "
                   "(fromChild). Inner node hit: descend to its near child (fromParent).";
        case VisitState::FromChild:
            return "fromChild: climbing back up from a finished child; no box test. At the root "
                   "the traversal is done. If the child we came from was this node's near child, "
                   "its far child is still to do: go to it (fromSibling). Otherwise this node is "
                   "finished too: go up to its parent (fromChild). These climbs are the extra "
                   "steps the stack-less traversal pays for keeping no stack (HDW11).";
        case VisitState::FromStack:
            if (axis)
                return "Popped from the stack: the far child of an earlier node whose near "
                       "subtree is finished. Its box is tested only now, so it is culled by any "
                       "hit found meanwhile (the same test, at the same moment, as the stack-less "
                       "traversal's fromSibling step).";
            return "Popped from the stack: a farther child deferred at its parent. Its entry "
                   "distance was checked against the closest hit when popped; visit it.";
    }
    return "Entered a node.";
}

}  // namespace

const char* kd_case_name(KdCase c) {
    static const char* const names[] = {"N1", "N2", "N3", "N4", "N5", "P1",
                                        "P2", "P3", "P4", "P5", "Z"};
    const auto i = static_cast<size_t>(c);
    return i < sizeof(names) / sizeof(names[0]) ? names[i] : "?";
}

std::string explain_kd_case(KdCase c) {
    switch (c) {
        case KdCase::N1:
        case KdCase::N2:
        case KdCase::N3:
        case KdCase::N4:
            return std::string(kd_case_name(c)) +
                   ": entry and exit points both lie on the negative (left) side of the split "
                   "plane: only the left child is visited.";
        case KdCase::P1:
        case KdCase::P2:
        case KdCase::P3:
        case KdCase::P4:
            return std::string(kd_case_name(c)) +
                   ": entry and exit points both lie on the positive (right) side of the split "
                   "plane: only the right child is visited.";
        case KdCase::N5:
            return "N5: the segment enters on the left side and leaves on the right: visit the "
                   "left child with the plane intersection as its exit point, push the right "
                   "child with the old exit point.";
        case KdCase::P5:
            return "P5: the segment enters on the right side and leaves on the left: visit the "
                   "right child first, push the left child.";
        case KdCase::Z:
            return "Z: the segment lies in the split plane: one child suffices (Havran's rule), "
                   "the primitives on the plane are referenced by it.";
    }
    return "kd case";
}

std::string explain_event(std::string_view traversal, const Event& e) {
    switch (e.type) {
        case EventType::NodeEnter:
            return explain_enter(traversal, static_cast<VisitState>(e.state));
        case EventType::BoxTest:
            if (e.flag)
                return "Box hit: the ray is inside the box for t in [" + num(e.a) + ", " +
                       num(e.b) +
                       "], which overlaps the interval still searched, so this subtree may hold "
                       "a closer hit.";
            return "Box missed (or it starts beyond the closest hit): nothing below this node can "
                   "be hit closer, so its whole subtree is culled.";
        case EventType::PrimTest:
            if (e.flag)
                return "Primitive " + std::to_string(e.node) + " hit at t = " + num(e.a) +
                       ", closer than the closest hit so far: it becomes the closest hit, and "
                       "every "
                       "later box test is culled at this distance.";
            return "Primitive " + std::to_string(e.node) +
                   " tested: no intersection closer than the closest hit so far.";
        case EventType::StackPush:
            return "Push node " + std::to_string(e.node) + " (entry distance " + num(e.a) +
                   "): it is deferred until the nearer subtree is finished; stack size " +
                   std::to_string(e.state) + ".";
        case EventType::StackPop:
            return "Pop node " + std::to_string(e.node) + " (entry distance " + num(e.a) +
                   "): the most recently deferred node is next; stack size " +
                   std::to_string(e.state) + ".";
        case EventType::LeafVisit:
            return "Leaf " + std::to_string(e.node) + " reached: test its primitives in order.";
        case EventType::IntervalChange:
            return "The interval still searched is now t in [" + num(e.a) + ", " + num(e.b) + "].";
        case EventType::KdCaseTaken:
            return explain_kd_case(static_cast<KdCase>(e.state));
        default:
            return std::string(event_type_name(e.type));
    }
}

}  // namespace accelscope
