// Traversal stepper (docs/algorithms.md sections 7 and 9): choose a ray (click the view, a
// secondary ray from the hit, or typed), choose the traversal (and a second one side by side), then
// step forward and back, run to the next leaf, hit or the end, scrub, or auto-play. Shows the state
// of each step: the current node and how it was reached, the stack with entry distances, the
// interval still searched, the closest hit, the running counts and what the algorithm does next.
#include <bit>
#include <cmath>
#include <cstdio>

#include "core/accel/structure_kinds.h"
#include "core/observer/event_names.h"
#include "core/stepper/step_explanation.h"
#include "ui/imgui_include.h"
#include "ui/panels.h"
#include "ui/param_widgets.h"
#include "ui/stepper_colors.h"

namespace accelscope {

namespace {

constexpr int kShownStack = 8;  // stack entries listed (top first) before "... k more"

void color_swatch(Rgba8 c, const char* label) {
    ImGui::ColorButton(label, ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(10, 10));
    ImGui::SameLine();
    ImGui::TextUnformatted(label);
}

void legend() {
    using namespace stepper_colors;
    color_swatch(kCurrent, "current");
    ImGui::SameLine();
    color_swatch(kVisited, "box hit");
    ImGui::SameLine();
    color_swatch(kCulled, "box missed");
    ImGui::SameLine();
    color_swatch(kStacked, "on stack");
    color_swatch(kSegment, "[t_min, t_max]");
    ImGui::SameLine();
    color_swatch(kRay, "ray");
    ImGui::SameLine();
    color_swatch(kHit, "closest hit");
    ImGui::SameLine();
    color_swatch(kOther, "2nd traversal");
    color_swatch(kPlane, "kd split plane");
}

std::string t_text(float t) {
    if (std::isinf(t)) return t > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.5g", double(t));
    return buf;
}

// Every traversal, grouped by structure ("bvh: stackless", "kdtree: ropes", "grid: dda").
bool traversal_combo(const char* label, Traversal& t) {
    bool changed = false;
    const std::string shown =
        std::string(structure_name(structure_of(t))) + ": " + traversal_name(t);
    if (ImGui::BeginCombo(label, shown.c_str())) {
        for (StructureKind k : structure_kinds()) {
            ImGui::TextDisabled("%s", structure_name(k));
            for (Traversal v : traversals_of(k))
                if (ImGui::Selectable(traversal_name(v), v == t)) {
                    changed = v != t;
                    t = v;
                }
        }
        ImGui::EndCombo();
    }
    return changed;
}

void ray_section(StepperState& s, Commands& out) {
    switch (s.source) {
        case StepperRaySource::None:
            ImGui::TextDisabled("no ray yet");
            break;
        case StepperRaySource::Pixel:
            ImGui::Text("primary ray through pixel %u, %u", s.pixel_x, s.pixel_y);
            break;
        case StepperRaySource::Secondary:
            ImGui::Text("secondary ray from a hit");
            break;
        case StepperRaySource::Typed:
            ImGui::Text("typed ray");
            break;
    }
    if (s.source != StepperRaySource::None)
        ImGui::TextDisabled("o (%.4g, %.4g, %.4g)  d (%.4g, %.4g, %.4g)", s.ray.origin.x,
                            s.ray.origin.y, s.ray.origin.z, s.ray.dir.x, s.ray.dir.y, s.ray.dir.z);
    if (s.pick_armed) {
        if (ImGui::Button("Cancel pick")) s.pick_armed = false;
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1, 0.85f, 0.2f, 1), "click a pixel of the view");
    } else if (ImGui::Button("Pick ray in view")) {
        s.pick_armed = true;
    }
    tooltip("the next click in the 3D view chooses the primary ray through that pixel");
    // Secondary: from the hit of the current ray.
    const bool hit = s.a && s.a->hit.valid();
    ImGui::BeginDisabled(!hit);
    if (ImGui::Button("Secondary from hit")) out.push(CommandKind::StepperSecondary);
    ImGui::EndDisabled();
    ImGui::SameLine();
    int bounce = s.bounce == Bounce::Mirror ? 0 : 1;
    ImGui::SetNextItemWidth(90);
    ImGui::Combo("##bounce", &bounce, "mirror\0diffuse\0");
    s.bounce = bounce == 0 ? Bounce::Mirror : Bounce::Diffuse;
    if (s.bounce == Bounce::Diffuse) {
        ImGui::SameLine();
        int sample = int(s.bounce_index);
        ImGui::SetNextItemWidth(70);
        if (ImGui::InputInt("sample", &sample)) s.bounce_index = uint32_t(std::max(0, sample));
    }
    if (ImGui::TreeNode("Type a ray")) {
        ImGui::InputFloat3("origin", &s.typed_origin.x, "%.5g");
        ImGui::InputFloat3("direction", &s.typed_dir.x, "%.5g");
        const bool valid = s.typed_dir != glm::vec3(0.0f) && std::isfinite(s.typed_dir.x) &&
                           std::isfinite(s.typed_dir.y) && std::isfinite(s.typed_dir.z);
        ImGui::BeginDisabled(!valid);
        if (ImGui::Button("Trace typed ray")) out.push(CommandKind::StepperTypedRay);
        ImGui::EndDisabled();
        if (!valid) {
            ImGui::SameLine();
            ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "direction must be non-zero and finite");
        }
        ImGui::TreePop();
    }
}

// A wide node's lanes in one row (docs/algorithms.md section 7.1): green cells hit, red missed,
// grey empty; the number in a hit cell is its visit rank (1: entered next). Below, per hit lane
// in visit order: the child and its entry distance.
void wide_lanes_section(const WideStep& w) {
    using namespace stepper_colors;
    const WideLanes& l = w.lanes;
    ImGui::Text("wide node %u: %d lanes tested at once, %d hit%s", w.node,
                std::popcount(unsigned(l.used)), l.hit_count(),
                l.by_distance ? ", nearest first" : ", lane order");
    constexpr float kCell = 26.0f;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (int i = 0; i < l.width; ++i) {
        const bool used = (l.used >> i) & 1u, hit = (l.hit >> i) & 1u;
        const Rgba8 c = !used ? Rgba8{90, 90, 90, 255} : hit ? kVisited : kCulled;
        const ImVec2 a(origin.x + float(i) * (kCell + 3.0f), origin.y);
        const ImVec2 b(a.x + kCell, a.y + kCell);
        dl->AddRectFilled(a, b, IM_COL32(c.r, c.g, c.b, 255));
        char label[8];
        const int rank = l.rank_of(i);
        std::snprintf(label, sizeof label, "%d", rank + 1);
        if (rank >= 0) dl->AddText(ImVec2(a.x + 8.0f, a.y + 5.0f), IM_COL32(0, 0, 0, 255), label);
        std::snprintf(label, sizeof label, "%d", i);
        dl->AddText(ImVec2(a.x + 8.0f, b.y + 1.0f), IM_COL32(200, 200, 200, 255), label);
    }
    ImGui::Dummy(ImVec2(float(l.width) * (kCell + 3.0f), kCell + 16.0f));
    for (int i = 0; i < l.hit_count(); ++i) {
        const BoxSeen& b = w.lane[l.order[i]];
        ImGui::BulletText("%d. lane %u: node %u, entry t %s", i + 1, unsigned(l.order[i]), b.node,
                          t_text(b.t_enter).c_str());
    }
}

void state_section(const char* title, const StepperState& s, const TraceRecording& rec,
                   const TraceState& st, size_t applied) {
    ImGui::Text("%s: event %zu / %zu", title, applied, rec.events.size());
    if (st.current != kInvalidId) {
        ImGui::Text("node %u, %s", st.current, visit_state_name(st.state));
        if (st.has_case) {
            ImGui::SameLine(0.0f, 0.0f);
            ImGui::Text(", case %s", kd_case_name(st.kd_case));
        }
    } else {
        ImGui::TextDisabled("not started");
    }
    ImGui::Text("interval [%s, %s]", t_text(st.t_min).c_str(), t_text(st.t_max).c_str());
    if (st.hit_prim != kInvalidId)
        ImGui::Text("closest hit: prim %u at t %s", st.hit_prim, t_text(st.hit_t).c_str());
    else
        ImGui::TextDisabled("closest hit: none yet");
    ImGui::Text("steps %llu, leaves %llu", static_cast<unsigned long long>(st.steps),
                static_cast<unsigned long long>(st.leaves));
    ImGui::Text("box tests %llu, prim tests %llu", static_cast<unsigned long long>(st.box_tests),
                static_cast<unsigned long long>(st.prim_tests));
    if (const char* no_stack = traversal_row(rec.traversal).no_stack) {
        ImGui::TextDisabled("no stack: %s", no_stack);
    } else {
        // Top of the stack first: the node popped next.
        ImGui::Text("stack (%zu)%s", st.stack.size(),
                    st.stack.empty() ? ": empty" : ", top first:");
        int shown = 0;
        for (auto it = st.stack.rbegin(); it != st.stack.rend() && shown < kShownStack;
             ++it, ++shown)
            ImGui::BulletText("node %u, entry t %s", it->node, t_text(it->t).c_str());
        if (st.stack.size() > size_t(kShownStack))
            ImGui::TextDisabled("  ... %zu more", st.stack.size() - size_t(kShownStack));
    }
    if (st.wide) wide_lanes_section(st.wide_step);
    if (applied > 0) {
        const Event& e = rec.events[applied - 1];
        ImGui::Separator();
        ImGui::Text("last: %s %u", event_type_name(e.type), e.node);
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted(explain_event(rec.traversal, e).c_str());
        ImGui::PopTextWrapPos();
    }
    (void)s;
}

}  // namespace

void draw_stepper_panel(StepperState& s, bool has_structure, bool bvh_active, Commands& out) {
    if (!has_structure) {
        ImGui::TextDisabled("build a structure first");
        return;
    }
    ray_section(s, out);
    ImGui::Separator();
    bool retrace = traversal_combo("traversal", s.traversal);
    retrace |= ImGui::Checkbox("any hit", &s.any_hit);
    ImGui::SameLine();
    retrace |= ImGui::Checkbox("side by side", &s.side_by_side);
    if (s.side_by_side) retrace |= traversal_combo("with", s.traversal_b);
    if (retrace) out.push(CommandKind::StepperRetrace);
    // BVH traversals step through the active BVH; the kd-tree and grid ones through the active
    // kd-tree / grid, or one the stepper builds with default parameters.
    if (!bvh_active && (structure_of(s.traversal) == StructureKind::Bvh ||
                        (s.side_by_side && structure_of(s.traversal_b) == StructureKind::Bvh)))
        ImGui::TextColored(ImVec4(1, 0.85f, 0.2f, 1),
                           "a BVH traversal needs a BVH as the active structure");
    if (!s.waiting_for.empty())
        ImGui::TextColored(ImVec4(1, 0.85f, 0.2f, 1), "building the %s for the stepper ...",
                           s.waiting_for.c_str());

    if (!s.has_trace()) {
        ImGui::TextDisabled("choose a ray to step through its traversal");
        return;
    }
    ImGui::TextDisabled("on %s", s.structure_name.c_str());
    // Controls.
    if (ImGui::Button("|<")) stepper_move(s, StepperMove::Start);
    ImGui::SameLine();
    if (ImGui::Button("<")) stepper_move(s, StepperMove::Back);
    ImGui::SameLine();
    if (ImGui::Button(s.playing ? "pause" : "play")) s.playing = !s.playing;
    ImGui::SameLine();
    if (ImGui::Button(">")) stepper_move(s, StepperMove::Forward);
    ImGui::SameLine();
    if (button("leaf", "run to the next leaf")) stepper_move(s, StepperMove::NextLeaf);
    ImGui::SameLine();
    if (button("hit", "run to the next primitive hit")) stepper_move(s, StepperMove::NextHit);
    ImGui::SameLine();
    if (ImGui::Button(">|")) stepper_move(s, StepperMove::End);
    const size_t end = s.end_position();
    int pos = int(s.position);
    if (ImGui::SliderInt(s.side_by_side && s.b ? "tests" : "events", &pos, 0, int(end))) {
        s.position = size_t(std::clamp(pos, 0, int(end)));
        s.playing = false;
    }
    ImGui::SliderFloat("speed", &s.speed, StepperState::kMinSpeed, StepperState::kMaxSpeed,
                       "%.1f /s", ImGuiSliderFlags_Logarithmic);
    legend();
    ImGui::Checkbox("hide the structure's boxes", &s.hide_structure_boxes);
    if (ImGui::Checkbox("predict", &s.predict.on)) {
        s.playing = false;
        s.predict.question.reset();
        s.predict.chosen = -1;
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "stop at each decision (the next node, what is pushed, the HDW11 state, "
            "the TA_B^rec case) and choose before it is shown; keeps a score");
    if (s.predict.on && s.side_by_side && s.b) {
        ImGui::TextDisabled("predict steps one traversal: turn side by side off");
    } else if (s.predict.on) {
        const TraceRecording& rec = *s.a;
        s.playing = false;
        s.position = draw_predict(
            s.predict, s.position,
            [&](size_t p) { return next_traversal_decision(rec.events, p, rec.traversal, s.ray); },
            [&](size_t e) { return explain_event(rec.traversal, rec.events[e]); });
    }
    ImGui::Separator();
    if (s.side_by_side && s.b) {
        const SequenceComparison& c = s.comparison;
        if (c.identical)
            ImGui::TextColored(ImVec4(0.4f, 0.9f, 0.4f, 1), "identical test sequences: %zu tests",
                               c.tests_a);
        else
            ImGui::TextColored(ImVec4(1, 0.5f, 0.3f, 1),
                               "test sequences differ from test %zu (%zu vs %zu tests)",
                               c.common + 1, c.tests_a, c.tests_b);
        ImGui::Text("steps: %llu vs %llu (ratio %.2f)", static_cast<unsigned long long>(c.steps_a),
                    static_cast<unsigned long long>(c.steps_b),
                    c.steps_a ? double(c.steps_b) / double(c.steps_a) : 0.0);
        if (ImGui::BeginTable("side", 2, ImGuiTableFlags_BordersInnerV)) {
            ImGui::TableNextColumn();
            state_section(traversal_name(s.a->traversal), s, *s.a, s.state_a, s.state_a.applied);
            ImGui::TableNextColumn();
            state_section(traversal_name(s.b->traversal), s, *s.b, s.state_b, s.state_b.applied);
            ImGui::EndTable();
        }
    } else {
        state_section(traversal_name(s.a->traversal), s, *s.a, s.state_a, s.state_a.applied);
    }
    if (s.position == end) {
        ImGui::Separator();
        if (s.a->hit.valid())
            ImGui::Text("result: prim %u at t %s", s.a->hit.prim, t_text(s.a->hit.t).c_str());
        else
            ImGui::Text("result: no hit");
    }
}

}  // namespace accelscope
