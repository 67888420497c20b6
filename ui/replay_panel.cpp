// Replay (BHH13 and BHH15, docs/algorithms.md sections 5, 6 and 9): record the insertion-based
// optimisation of a copy of the active structure's tree, or an incremental build of the scene,
// then step forward and back, run to the end of the update, of the pass, of the insertion or of
// the global update, scrub, or auto-play over the recorded events. Shows the current event and
// what it means, the pass, the update, the counts, the tree cost, and the tree-cost curve over the
// events with the current step and the global updates marked (a click on the curve moves there).
// The 3D overlay (app/explorer/replay_controller.cpp) shows the removed node or the leaf being
// inserted, the candidates popped by the current search coloured by induced cost, and the chosen
// position; for an incremental build also the tree so far and the inserted triangles (the rest
// ghosted).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/bvh/build/bvh_param_table.h"
#include "core/observer/event_names.h"
#include "core/render/color_map.h"
#include "ui/imgui_include.h"
#include "ui/panels.h"
#include "ui/param_widgets.h"
#include "ui/replay_colors.h"

namespace accelscope {

namespace {

ImU32 to_u32(Rgba8 c) { return IM_COL32(c.r, c.g, c.b, 255); }

void color_swatch(Rgba8 c, const char* label) {
    ImGui::ColorButton(label, ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(10, 10));
    ImGui::SameLine();
    ImGui::TextUnformatted(label);
}

void legend(const ReplayState& s) {
    using namespace replay_colors;
    const InsertionStep& st = s.step;
    if (s.incremental()) {
        color_swatch(kTree, "tree so far");
        ImGui::SameLine();
        ImGui::TextDisabled("(grey ghost: triangles not inserted yet)");
    }
    color_swatch(kRemoved, "removed node");
    ImGui::SameLine();
    color_swatch(kInserting, "being inserted");
    ImGui::SameLine();
    color_swatch(kRefit, "refit");
    color_swatch(kSibling, "chosen sibling");
    ImGui::SameLine();
    color_swatch(kParent, "new parent");
    // The candidates' colour bar: viridis over the search's induced costs.
    ImGui::TextUnformatted("candidates popped:");
    ImGui::SameLine();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    constexpr float kBarW = 80.0f, kBarH = 10.0f;
    constexpr int kSteps = 16;
    for (int i = 0; i < kSteps; ++i) {
        const float x0 = p.x + kBarW * float(i) / kSteps, x1 = p.x + kBarW * float(i + 1) / kSteps;
        dl->AddRectFilled(
            ImVec2(x0, p.y + 2), ImVec2(x1, p.y + 2 + kBarH),
            to_u32(viridis(replay_colors::candidate_shade((float(i) + 0.5f) / kSteps))));
    }
    ImGui::Dummy(ImVec2(kBarW, kBarH + 2));
    tooltip("induced cost, low (dark) to high (yellow) over the current search");
    if (st.search >= 0) {
        ImGui::SameLine();
        ImGui::TextDisabled("induced cost %.4g .. %.4g", double(st.induced_min),
                            double(st.induced_max));
    }
}

const char* phase_text(InsertionStep::Phase p) {
    switch (p) {
        case InsertionStep::Phase::Start:
            return "start";
        case InsertionStep::Phase::PassEnd:
            return "pass end";
        case InsertionStep::Phase::Removing:
            return "removing (refits)";
        case InsertionStep::Phase::Removed:
            return "removed";
        case InsertionStep::Phase::Searching:
            return "searching";
        case InsertionStep::Phase::Inserted:
            return "inserted";
        case InsertionStep::Phase::Adding:
            return "inserting a triangle (search)";
        case InsertionStep::Phase::Added:
            return "triangle inserted";
    }
    return "";
}

// The tree cost over the events, the current position marked; a click or drag moves there.
void cost_curve(ReplayState& s) {
    const InsertionRecording& r = *s.rec;
    if (r.cost_curve.empty()) return;
    double lo = r.cost_curve.front().cost, hi = lo;
    for (const auto& q : r.cost_curve) {
        lo = std::min(lo, q.cost);
        hi = std::max(hi, q.cost);
    }
    if (hi <= lo) hi = lo + std::max(1e-9, std::abs(lo) * 1e-6);
    char top[32], bottom[32];
    std::snprintf(top, sizeof top, "%.5g", hi);
    std::snprintf(bottom, sizeof bottom, "%.5g", lo);
    ImGui::TextUnformatted("tree cost C(T) over the events (one primitive per leaf)");
    const float label_w =
        std::max(ImGui::CalcTextSize(top).x, ImGui::CalcTextSize(bottom).x) + 6.0f;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float w = std::max(60.0f, ImGui::GetContentRegionAvail().x - label_w), h = 110.0f;
    const ImVec2 p0(origin.x + label_w, origin.y), p1(p0.x + w, p0.y + h);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(p0, p1, IM_COL32(20, 20, 26, 255));
    dl->AddRect(p0, p1, IM_COL32(90, 90, 100, 255));
    const double n = double(std::max<size_t>(1, r.events.size()));
    const auto px = [&](size_t pos) { return p0.x + float(double(pos) / n) * w; };
    // Incremental builds: the global updates as shaded spans (under the curve).
    for (const auto& g : r.global_updates) {
        const Rgba8 c = replay_colors::kGlobalUpdate;
        dl->AddRectFilled(ImVec2(px(g.begin), p0.y + 1),
                          ImVec2(std::max(px(g.end), px(g.begin) + 1.0f), p1.y - 1),
                          IM_COL32(c.r, c.g, c.b, 60));
        dl->AddLine(ImVec2(px(g.begin), p0.y + 1), ImVec2(px(g.begin), p1.y - 1),
                    IM_COL32(c.r, c.g, c.b, 255), 1.5f);
    }
    dl->AddText(ImVec2(origin.x, p0.y), IM_COL32(200, 200, 200, 255), top);
    dl->AddText(ImVec2(origin.x, p1.y - ImGui::GetTextLineHeight()), IM_COL32(200, 200, 200, 255),
                bottom);
    const auto py = [&](double c) {
        return p1.y - 3.0f - float((c - lo) / (hi - lo)) * (h - 6.0f);
    };
    // Steps: the cost holds from one point to the next; one vertex pair per pixel column at most.
    std::vector<ImVec2> line;
    line.reserve(std::min<size_t>(r.cost_curve.size() * 2, size_t(w) * 4 + 4));
    float last_x = -1e30f;
    for (size_t i = 0; i < r.cost_curve.size(); ++i) {
        const float x = px(r.cost_curve[i].position), y = py(r.cost_curve[i].cost);
        if (!line.empty() && x - last_x < 1.0f && i + 1 < r.cost_curve.size()) {
            line.back().y = y;  // same column: keep the latest value
            continue;
        }
        if (!line.empty()) line.emplace_back(x, line.back().y);
        line.emplace_back(x, y);
        last_x = x;
    }
    line.emplace_back(p1.x, line.back().y);
    dl->AddPolyline(line.data(), int(line.size()), IM_COL32(120, 200, 255, 255), 0, 1.5f);
    // Pass ends.
    for (size_t k = 1; k < r.tree_costs.size(); ++k) {
        const float x = px(r.tree_costs[k] + 1);
        dl->AddLine(ImVec2(x, p0.y + 1), ImVec2(x, p1.y - 1), IM_COL32(255, 255, 255, 40));
    }
    // The current step.
    const float cx = px(s.position);
    dl->AddLine(ImVec2(cx, p0.y), ImVec2(cx, p1.y), IM_COL32(255, 210, 60, 255), 1.5f);
    dl->AddCircleFilled(ImVec2(cx, py(s.step.cost)), 4.0f, IM_COL32(255, 210, 60, 255));
    ImGui::SetCursorScreenPos(p0);
    ImGui::InvisibleButton("##cost_curve", ImVec2(w, h));
    if (ImGui::IsItemActive()) {
        const float f = std::clamp((ImGui::GetIO().MousePos.x - p0.x) / w, 0.0f, 1.0f);
        s.position = std::min(r.events.size(), size_t(std::llround(double(f) * n)));
        s.playing = false;
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            r.global_updates.empty()
                ? "click or drag to move the replay there; faint lines: pass ends"
                : "click or drag to move the replay there; orange spans: global updates "
                  "(BHH13 passes), faint lines: pass ends");
    ImGui::SetCursorScreenPos(ImVec2(origin.x, p1.y + 2));
    ImGui::TextDisabled("events 0 .. %zu (x); the marker: event %zu, cost %.6g", r.events.size(),
                        s.position, s.step.cost);
}

void search_events_combo(ReplayState& s) {
    static constexpr SearchEvents kOptions[] = {SearchEvents::Auto, SearchEvents::On,
                                                SearchEvents::Off};
    const auto name = [](SearchEvents e) {
        return e == SearchEvents::Auto ? "auto" : e == SearchEvents::On ? "on" : "off";
    };
    if (ImGui::BeginCombo("search events", name(s.search_events))) {
        for (SearchEvents e : kOptions)
            if (ImGui::Selectable(name(e), e == s.search_events)) s.search_events = e;
        ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "record the candidates and refits of every insertion's search (about 100 events of "
            "16 bytes per triangle); auto: on up to %zu triangles",
            kRecordSearchEventsMaxPrims);
}

// The streaming preview: BHH15 on a background job, chunks nearest the camera first, the view
// ray-traced from the tree built so far.
void stream_controls(ReplayState& s, const std::string& err, Commands& out) {
    auto& st = s.stream;
    if (st.shown) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::TreeNode("Streaming preview")) return;
    int chunks = int(st.chunks);
    if (ImGui::InputInt("chunks", &chunks))
        st.chunks = uint32_t(std::clamp<int64_t>(chunks, 1, ReplayState::Stream::kMaxChunks));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the scene arrives in this many chunks, nearest the camera first (1..%u)",
                          ReplayState::Stream::kMaxChunks);
    ImGui::SliderFloat("delay", &st.delay_ms, 0.0f, ReplayState::Stream::kMaxDelayMs, "%.0f ms",
                       ImGuiSliderFlags_AlwaysClamp);
    tooltip("pause after each chunk: how fast the geometry arrives");
    ImGui::BeginDisabled(!err.empty());
    if (ImGui::Button(st.running ? "Restart" : "Start")) out.push(CommandKind::StreamStart);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "build the scene's BVH incrementally from the camera outwards (the BHH15 parameters "
            "above, order aside), ray-tracing the view from the tree after every chunk");
    ImGui::SameLine();
    ImGui::BeginDisabled(!st.running);
    if (ImGui::Button("Stop")) out.push(CommandKind::StreamStop);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!st.finished);
    if (ImGui::Button("Add tree")) out.push(CommandKind::StreamAddStructure);
    ImGui::EndDisabled();
    tooltip("put the finished tree into the Structures list");
    if (st.shown) {
        ImGui::SameLine();
        if (ImGui::Button("Close preview")) {
            st.shown = false;
            out.push(CommandKind::StreamStop);
        }
        ImGui::ProgressBar(st.total ? float(double(st.inserted) / double(st.total)) : 0.0f,
                           ImVec2(-1.0f, 0.0f));
        ImGui::Text("%llu / %llu triangles, chunk %u / %u, %u previews, %.2f s%s",
                    static_cast<unsigned long long>(st.inserted),
                    static_cast<unsigned long long>(st.total), st.chunks_done, st.chunks,
                    st.renders, st.seconds,
                    st.finished  ? ", done"
                    : st.running ? ""
                                 : ", stopped");
    }
    ImGui::TreePop();
}

}  // namespace

void draw_replay_panel(ReplayState& s, BvhBuildParams& params, const BuiltStructure* active,
                       Commands& out) {
    int source = int(s.source);
    ImGui::RadioButton("BHH13 optimisation", &source, int(RecordingKind::Optimisation));
    tooltip("record the insertion-based optimisation of the active structure");
    ImGui::SameLine();
    ImGui::RadioButton("BHH15 incremental build", &source, int(RecordingKind::IncrementalBuild));
    tooltip("record an incremental build of the whole scene");
    s.source = RecordingKind(source);
    const bool incremental_source = s.source == RecordingKind::IncrementalBuild;
    const bool can_record = incremental_source || (active && active->bvh());
    if (!can_record)
        ImGui::TextDisabled(
            active ? "the active structure is not a BVH: BHH13 optimises BVHs (make a BVH active)"
                   : "build a BVH first: BHH13 optimises the active structure");
    if (ImGui::TreeNode(incremental_source ? "BHH15 parameters" : "BHH13 parameters")) {
        if (incremental_source) param_rows_widgets(incremental_param_rows(), &params.incremental);
        param_rows_widgets(insertion_opt_param_rows(), &params.insertion);
        if (incremental_source) search_events_combo(s);
        ImGui::TreePop();
    }
    std::string err = validate(params.insertion);
    if (err.empty() && incremental_source) err = validate(params.incremental);
    ImGui::BeginDisabled(!err.empty() || !can_record || s.recording);
    if (ImGui::Button("Record")) out.push(CommandKind::ReplayRecord);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            incremental_source
                ? "build the scene's BVH incrementally on a background job, recording every "
                  "insertion and global update"
                : "optimise a copy of the active structure's tree, recording every step (the "
                  "structure itself is unchanged)");
    if (!err.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", err.c_str());
    if (incremental_source) stream_controls(s, err, out);
    if (s.recording) {
        ImGui::ProgressBar(s.record_progress, ImVec2(-70.0f, 0.0f));
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) out.push(CommandKind::ReplayCancel);
    }
    if (!s.has_recording()) {
        if (incremental_source)
            ImGui::TextDisabled("record to replay the incremental build of the scene");
        else
            ImGui::TextDisabled("record to replay the optimisation of %s",
                                active ? active->name.c_str() : "-");
        return;
    }
    const InsertionRecording& r = *s.rec;
    const bool incremental = s.incremental();
    if (!incremental_source)
        ImGui::SameLine();  // beside Record (incremental: below the streaming preview)
    if (ImGui::Button("Add result as a structure")) out.push(CommandKind::ReplayAddStructure);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(incremental
                              ? "put the built (compacted) tree into the Structures list"
                              : "put the optimised (compacted) tree into the Structures list");
    if (incremental) {
        ImGui::TextDisabled(
            "BHH15 on the scene, %.3f s: %zu events (%zu bytes, %.1f per triangle)%s", r.seconds,
            r.events.size(), r.bytes(),
            double(r.events.size()) / double(std::max<size_t>(1, r.order.size())),
            r.has_search_events ? "" : ", searches not recorded");
        ImGui::TextDisabled("%zu triangles, %zu global updates, %zu passes, final cost %.6g",
                            r.order.size(), r.global_updates.size(), r.log.passes.size(),
                            r.log.final_cost);
    } else {
        ImGui::TextDisabled("on %s, %.3f s: %zu events (%zu bytes)", s.structure_name.c_str(),
                            r.seconds, r.events.size(), r.bytes());
        ImGui::TextDisabled("%zu updates in %zu passes, cost %.6g -> %.6g%s", r.updates.size(),
                            r.log.passes.size(), r.log.initial_cost, r.log.final_cost,
                            r.log.reverted ? " (reverted)" : "");
    }
    ImGui::Separator();
    // Controls.
    if (button("|<", "start (the initial tree)")) replay_move(s, ReplayMove::Start);
    ImGui::SameLine();
    if (button("<", "one event back; key: left")) replay_move(s, ReplayMove::Back);
    ImGui::SameLine();
    if (ImGui::Button(s.playing ? "pause" : "play")) {
        if (!s.playing && s.position == s.end_position()) s.position = 0;
        s.playing = !s.playing;
    }
    tooltip("auto-play at the speed below (at the end: from the start); key: space");
    ImGui::SameLine();
    if (button(">", "one event forward; key: right")) replay_move(s, ReplayMove::Forward);
    ImGui::SameLine();
    if (button("update", "to the end of the update (both children re-inserted)"))
        replay_move(s, ReplayMove::NextUpdate);
    ImGui::SameLine();
    if (button("pass", "to the end of the pass (its tree cost)"))
        replay_move(s, ReplayMove::NextPass);
    ImGui::SameLine();
    if (incremental) {
        if (button("insertion", "to the end of the next triangle's insertion"))
            replay_move(s, ReplayMove::NextInsertion);
        ImGui::SameLine();
        if (button("global", "to the end of the next global update"))
            replay_move(s, ReplayMove::NextGlobalUpdate);
        ImGui::SameLine();
    }
    if (button(">|", "end (the optimised tree)")) replay_move(s, ReplayMove::End);
    const size_t end = s.end_position();
    int pos = int(std::min<size_t>(s.position, size_t(INT32_MAX)));
    if (ImGui::SliderInt("events", &pos, 0, int(std::min<size_t>(end, size_t(INT32_MAX))))) {
        s.position = size_t(std::max(pos, 0));
        s.playing = false;
    }
    ImGui::SliderFloat("speed", &s.speed, ReplayState::kMinSpeed, ReplayState::kMaxSpeed,
                       "%.0f events/s", ImGuiSliderFlags_Logarithmic);
    legend(s);
    ImGui::Checkbox("hide the structure's boxes", &s.hide_structure_boxes);
    if (incremental) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(90.0f);
        ImGui::SliderInt("tree depth", &s.tree_depth, 0, ReplayState::kMaxTreeDepth);
        tooltip("the tree built so far is drawn to this depth (0: not drawn)");
    }
    ImGui::Separator();
    // The state at the position.
    const InsertionStep& st = s.step;
    ImGui::Text("event %zu / %zu, pass %u of %zu, %s", s.position, end, st.pass,
                r.log.passes.size(), phase_text(st.phase));
    if (incremental) {
        ImGui::Text("triangles inserted %llu / %zu",
                    static_cast<unsigned long long>(st.prims_inserted), r.order.size());
        if (st.global_update != SIZE_MAX)
            ImGui::Text("in global update %zu / %zu", st.global_update + 1,
                        r.global_updates.size());
        if (st.leaf != kInvalidId)
            ImGui::Text("triangle %u as leaf %u%s", st.prim, st.leaf,
                        st.phase == InsertionStep::Phase::Added && st.parent != kInvalidId
                            ? ""
                            : " (searching)");
    }
    if (st.update != SIZE_MAX)
        ImGui::Text("update %zu / %zu: node %u removed", st.update + 1, r.updates.size(),
                    st.removed);
    ImGui::Text("updates done %llu, candidates popped %llu",
                static_cast<unsigned long long>(st.updates_done),
                static_cast<unsigned long long>(st.candidates));
    ImGui::Text("tree cost %.6g", st.cost);
    if ((st.phase == InsertionStep::Phase::Inserted || st.phase == InsertionStep::Phase::Added) &&
        st.parent != kInvalidId)
        ImGui::Text("inserted beside node %u under node %u", st.sibling, st.parent);
    if (s.position > 0) {
        const Event& e = r.events[s.position - 1];
        if (e.type == EventType::TreeCost)
            ImGui::Text("last: %s %.6g", event_type_name(e.type), double(e.a));
        else
            ImGui::Text("last: %s %u", event_type_name(e.type), e.node);
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted(explain_insertion_event(r, s.position - 1).c_str());
        ImGui::PopTextWrapPos();
    } else {
        ImGui::TextDisabled("at the start: the initial tree");
    }
    if (ImGui::Checkbox("predict", &s.predict.on)) {
        s.playing = false;
        s.predict.question.reset();
        s.predict.chosen = -1;
    }
    tooltip(
        "stop before each insertion and choose beside which candidate of its search the node "
        "goes; keeps a score");
    if (s.predict.on) {
        s.playing = false;
        s.position = draw_predict(
            s.predict, s.position, [&](size_t p) { return next_replay_decision(r.events, p); },
            [&](size_t e) { return explain_insertion_event(r, e); });
    }
    ImGui::Separator();
    cost_curve(s);
}

}  // namespace accelscope
