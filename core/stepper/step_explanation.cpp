#include "core/stepper/step_explanation.h"

#include <bit>
#include <cstdio>

#include "core/accel/traversals.h"
#include "core/observer/event_names.h"
#include "core/observer/wide_lanes.h"

namespace accelscope {

namespace {

std::string num(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", double(v));
    return buf;
}

std::string lane_list(const uint8_t* lanes, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += (i ? ", " : "") + std::to_string(lanes[i]);
    return out;
}

// docs/algorithms.md section 7.1: one SIMD test covers every child box of a wide node.
std::string explain_wide_lanes(const Event& e) {
    const WideLanes w = wide_lanes_of(e);
    const int used = std::popcount(unsigned(w.used)), hits = w.hit_count();
    std::string text = "Wide node " + std::to_string(e.node) + ": its " + std::to_string(used) +
                       " child boxes were tested at once, one SIMD lane each. ";
    if (hits == 0)
        return text +
               "No lane hit: nothing below this node can be hit closer, so the next "
               "node comes from the stack.";
    text += "Lanes hit: " + std::to_string(hits) + " of " + std::to_string(used) + ". ";
    text += w.by_distance ? "Ordered by entry distance, nearest first: "
                          : "In lane order (an any-hit traversal needs no sorting): ";
    text += "lane " + lane_list(w.order, hits) + ". Lane " + std::to_string(w.order[0]) +
            "'s child is entered next";
    if (hits > 1) text += "; the others are pushed last-visited first, so they pop in this order";
    return text + ".";
}

}  // namespace

const char* kd_case_name(KdCase c) {
    static const char* const names[] = {"N1", "N2", "N3", "N4", "N5", "P1",
                                        "P2", "P3", "P4", "P5", "Z"};
    const auto i = static_cast<size_t>(c);
    return i < sizeof(names) / sizeof(names[0]) ? names[i] : "?";
}

// The cases as core/kdtree/kd_traverse_recursive.h decides them (docs/algorithms.md section 3):
// "on the plane" means within its tolerance, so the touching cases visit both children.
std::string explain_kd_case(KdCase c) {
    switch (c) {
        case KdCase::N1:
            return "N1: the segment ends before the split plane on its negative (left) side "
                   "(or runs parallel to it there): only the left child is visited.";
        case KdCase::N2:
            return "N2: the ray goes towards negative coordinates and the segment starts past "
                   "the split plane, on its left side: only the left child is visited.";
        case KdCase::P1:
            return "P1: the segment ends before the split plane on its positive (right) side "
                   "(or runs parallel to it there): only the right child is visited.";
        case KdCase::P2:
            return "P2: the ray goes towards positive coordinates and the segment starts past "
                   "the split plane, on its right side: only the right child is visited.";
        case KdCase::N3:
        case KdCase::P3:
            return std::string(kd_case_name(c)) +
                   ": the segment's exit point lies on the split plane: the near child is "
                   "visited up to the plane and the far child is pushed for its single point, "
                   "so a triangle lying on the plane is not missed.";
        case KdCase::N4:
        case KdCase::P4:
            return std::string(kd_case_name(c)) +
                   ": the segment's entry point lies on the split plane: the near child is "
                   "visited for that point and the far child, which holds the rest of the "
                   "segment, is pushed.";
        case KdCase::N5:
            return "N5: the segment enters on the left side and leaves on the right: visit the "
                   "left child with the plane intersection as its exit point, push the right "
                   "child with the old exit point.";
        case KdCase::P5:
            return "P5: the segment enters on the right side and leaves on the left: visit the "
                   "right child first, push the left child.";
        case KdCase::Z:
            return "Z: the ray lies in the split plane: both children are visited over the same "
                   "segment, since a primitive touching the plane from either side can be hit.";
    }
    return "kd case";
}

std::string explain_event(Traversal traversal, const Event& e) {
    switch (e.type) {
        case EventType::NodeEnter: {
            const char* text =
                enter_text_of(traversal_row(traversal), static_cast<VisitState>(e.state));
            return text ? text : "Entered a node.";
        }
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
        case EventType::WideLanes:
            return explain_wide_lanes(e);
        default:
            return std::string(event_type_name(e.type));
    }
}

}  // namespace accelscope
