#include "core/stepper/predict.h"

#include <algorithm>
#include <bit>

#include "core/observer/event_names.h"
#include "core/stepper/step_explanation.h"
#include "core/stepper/trace_replay.h"

namespace accelscope {

namespace {

constexpr size_t kMaxChoices = 4;

std::string node_label(uint32_t n) { return "node " + std::to_string(n); }

// The right node and up to kMaxChoices - 1 others from `candidates`, in id order.
PredictQuestion node_question(std::string question, uint32_t right,
                              std::vector<uint32_t> candidates, size_t event) {
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::erase(candidates, right);
    if (candidates.size() > kMaxChoices - 1) candidates.resize(kMaxChoices - 1);
    candidates.push_back(right);
    std::sort(candidates.begin(), candidates.end());
    PredictQuestion q;
    q.answer_event = event;
    q.question = std::move(question);
    for (uint32_t c : candidates) q.choices.push_back(node_label(c));
    q.correct = size_t(std::find(candidates.begin(), candidates.end(), right) - candidates.begin());
    return q;
}

}  // namespace

std::optional<PredictQuestion> next_traversal_decision(std::span<const Event> events,
                                                       size_t position, Traversal traversal,
                                                       const Ray& ray) {
    const bool stackless = traversal_row(traversal).no_stack != nullptr;
    for (size_t i = std::max<size_t>(position, 1); i < events.size(); ++i) {
        const Event& e = events[i];
        if (e.type == EventType::KdCaseTaken) {
            PredictQuestion q;
            q.answer_event = i;
            q.question = "Which TA_B^rec case applies at " + node_label(e.node) +
                         " (where the ray enters and leaves the node against its split plane)?";
            for (int c = 0; c <= int(KdCase::Z); ++c) q.choices.push_back(kd_case_name(KdCase(c)));
            q.correct = size_t(e.state);
            return q;
        }
        if (e.type == EventType::NodeEnter && stackless) {
            // HDW11: the next state follows from the last one and the box test.
            PredictQuestion q;
            q.answer_event = i;
            q.question =
                "Which state does the stack-less traversal take next (the parent links "
                "say where it goes)?";
            for (VisitState s :
                 {VisitState::FromParent, VisitState::FromSibling, VisitState::FromChild})
                q.choices.push_back(visit_state_name(s));
            if (VisitState(e.state) == VisitState::Root) continue;
            q.correct = size_t(std::min<uint16_t>(e.state, 2));
            return q;
        }
        if (e.type != EventType::NodeEnter && e.type != EventType::StackPush) continue;
        // The candidates are what the traversal has seen before this event: the boxes hit since
        // the current node was entered, the stack's top entries, the boxes it missed.
        const TraceState st = replay_trace(events, i, ray);
        std::vector<uint32_t> candidates;
        for (const BoxSeen& b : st.node_boxes)
            if (b.hit) candidates.push_back(b.node);
        for (auto it = st.stack.rbegin(); it != st.stack.rend() && candidates.size() < 6; ++it)
            candidates.push_back(it->node);
        for (const BoxSeen& b : st.node_boxes)
            if (!b.hit) candidates.push_back(b.node);
        std::erase(candidates, e.node);
        if (candidates.empty()) continue;  // one way on: not a decision
        if (e.type == EventType::StackPush)
            return node_question(
                "Which node does the traversal push onto the stack (to visit "
                "later)?",
                e.node, candidates, i);
        return node_question("Which node does the traversal enter next?", e.node, candidates, i);
    }
    return std::nullopt;
}

std::optional<PredictQuestion> next_replay_decision(std::span<const Event> events,
                                                    size_t position) {
    std::vector<uint32_t> popped;  // the current search's candidates
    for (size_t i = 0; i < events.size(); ++i) {
        const Event& e = events[i];
        if (e.type == EventType::NodeRemoved || e.type == EventType::LeafAdded) popped.clear();
        if (e.type == EventType::CandidatePopped) popped.push_back(e.node);
        if (e.type != EventType::NodeInserted || i < position) {
            if (e.type == EventType::NodeInserted) popped.clear();
            continue;
        }
        const uint32_t sibling = std::bit_cast<uint32_t>(e.a);
        std::vector<uint32_t> others = popped;
        std::erase(others, sibling);
        if (others.empty()) {
            popped.clear();
            continue;  // the search had one place: not a decision
        }
        PredictQuestion q = node_question(
            "The search popped these candidates: beside which one is the node inserted?", sibling,
            others, i);
        for (std::string& c : q.choices) c = "beside " + c;
        return q;
    }
    return std::nullopt;
}

}  // namespace accelscope
