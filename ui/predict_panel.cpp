// Predict mode in the Stepper and Replay panels (ui/predict_state.h).
#include "ui/imgui_include.h"
#include "ui/predict_state.h"

namespace accelscope {

size_t draw_predict(PredictState& p, size_t position,
                    const std::function<std::optional<PredictQuestion>(size_t)>& next,
                    const std::function<std::string(size_t)>& explain) {
    if (!p.on) return position;
    // A question for the position: moved there, or on from where the student moved to.
    if (!p.question || (position != p.question->answer_event && p.chosen < 0)) {
        p.question = next(position);
        p.chosen = -1;
        p.finished = !p.question;
        if (p.question) position = p.question->answer_event;
    }
    ImGui::Separator();
    ImGui::Text("predict: score %u of %u", p.right, p.asked);
    if (p.finished || !p.question) {
        ImGui::TextDisabled("no decision left after this step");
        return position;
    }
    const PredictQuestion& q = *p.question;
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(q.question.c_str());
    ImGui::PopTextWrapPos();
    for (size_t i = 0; i < q.choices.size(); ++i) {
        const bool answered = p.chosen >= 0;
        const bool is_right = i == q.correct, is_chosen = int(i) == p.chosen;
        if (answered && (is_right || is_chosen))
            ImGui::PushStyleColor(ImGuiCol_Button, is_right ? ImVec4(0.15f, 0.55f, 0.2f, 1.0f)
                                                            : ImVec4(0.65f, 0.15f, 0.15f, 1.0f));
        ImGui::BeginDisabled(answered);
        if (ImGui::Button(q.choices[i].c_str()) && !answered) {
            p.chosen = int(i);
            ++p.asked;
            p.right += is_right ? 1u : 0u;
            position = q.answer_event + 1;  // the decision shown: its event applied
        }
        ImGui::EndDisabled();
        if (answered && (is_right || is_chosen)) ImGui::PopStyleColor();
        if (i + 1 < q.choices.size() && (i + 1) % 4 != 0) ImGui::SameLine();
    }
    if (p.chosen < 0) return position;
    ImGui::TextColored(size_t(p.chosen) == q.correct ? ImVec4(0.4f, 0.9f, 0.4f, 1.0f)
                                                     : ImVec4(1.0f, 0.45f, 0.4f, 1.0f),
                       size_t(p.chosen) == q.correct ? "right" : "no: it is %s",
                       q.choices[q.correct].c_str());
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(explain(q.answer_event).c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("continue")) {  // on to the next decision
        p.question.reset();
        p.chosen = -1;
    }
    return position;
}

}  // namespace accelscope
