#include "app/explorer_replay.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <vector>

#include "core/bvh/bvh_stats.h"
#include "core/observer/event_names.h"
#include "core/render/color_map.h"
#include "ui/replay_colors.h"

namespace accelscope {

namespace {

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f s", s);
    return buf;
}

}  // namespace

std::string ExplorerReplay::init() { return boxes_.init(); }

void ExplorerReplay::record(ExplorerState& state) {
    ReplayState& s = state.replay;
    const BuiltStructure* active = state.structures.active();
    if (!state.tree || state.tree->empty() || !active) {
        state.log.error("replay: no structure to optimise");
        return;
    }
    if (const std::string err = validate(state.params.insertion); !err.empty()) {
        state.log.error("replay: " + err);
        return;
    }
    if (!prims_) prims_ = std::make_unique<BuildPrims>(make_build_prims(scene_));
    auto rec = std::make_shared<InsertionRecording>(record_insertion_optimisation(
        *state.tree, *prims_, state.params.insertion, active->params.cost));
    recorded_params_ = active->params;
    s.params = state.params.insertion;
    s.structure_name = active->name;
    s.rec = std::move(rec);
    s.position = std::min(s.position, s.end_position());
    s.playing = false;
    s.play_clock = 0.0;
    state.log.info("replay: recorded BHH13 on " + active->name + " in " +
                   seconds_text(s.rec->seconds) + ", " + std::to_string(s.rec->events.size()) +
                   " events, " + std::to_string(s.rec->updates.size()) + " updates");
}

void ExplorerReplay::add_structure(ExplorerState& state) {
    const InsertionRecording& r = *state.replay.rec;
    BuiltStructure b;
    b.params = recorded_params_;
    if (b.params.builder != BvhBuilder::InsertionOpt) b.params.insertion_from = b.params.builder;
    if (b.params.insertion_from == BvhBuilder::InsertionOpt)
        b.params.insertion_from = BvhBuilder::BinnedSah;
    b.params.builder = BvhBuilder::InsertionOpt;
    b.params.insertion = state.replay.params;
    b.bvh = optimised_bvh(r, b.params.max_leaf, b.params.max_depth);
    if (b.bvh.empty()) {
        state.log.error("replay: the recording does not replay");
        return;
    }
    b.stats = compute_stats(b.bvh, b.params.cost);
    b.seconds = r.seconds;
    const BuiltStructure& added = state.structures.add(std::move(b));
    state.log.info("replay: added " + added.name + " (the optimised tree of " +
                   state.replay.structure_name + ")");
}

void ExplorerReplay::update(ExplorerState& state, double dt) {
    ReplayState& s = state.replay;
    if (s.record_requested) {
        s.record_requested = false;
        record(state);
    }
    if (!s.rec) {
        replayer_.reset();
        rec_.reset();
        return;
    }
    if (s.add_structure_requested) {
        s.add_structure_requested = false;
        add_structure(state);
    }
    if (s.rec != rec_) {  // a new recording
        rec_ = s.rec;
        replayer_ = std::make_unique<InsertionReplayer>(*rec_);
        shown_ = ~size_t(0);
    }
    if (s.playing) {
        s.play_clock += dt * double(s.speed);
        const auto advance = size_t(s.play_clock);
        s.play_clock -= double(advance);
        s.position = std::min(s.end_position(), s.position + advance);
        if (s.position == s.end_position()) s.playing = false;
    }
    s.position = std::min(s.position, s.end_position());
    if (s.position != shown_) {
        shown_ = s.position;
        if (!replayer_->seek(s.position))
            state.log.error("replay: the recording does not fit its tree");
        s.step = describe_insertion_step(*rec_, s.position);
        rebuild_overlay(state);
    }
}

void ExplorerReplay::rebuild_overlay(const ExplorerState& state) {
    using namespace replay_colors;
    const ReplayState& s = state.replay;
    const InsertionStep& st = s.step;
    const DynamicBvh& t = replayer_->tree();
    const InsertionRecording& r = *rec_;
    std::vector<BoxInstance> boxes;
    // Boxes of different roles often coincide (the new parent's box is its sibling's, the removed
    // node's may be its parent's): each role is drawn grown by its own small margin, so coinciding
    // boxes show as parallel outlines instead of hiding each other.
    const float eps = 0.002f * glm::length(scene_.bounds.extent());
    const auto add_box = [&](const Aabb& b, Rgba8 c, float grow) {
        if (!b.is_empty())
            boxes.push_back({b.min - glm::vec3(grow * eps), b.max + glm::vec3(grow * eps), c});
    };
    const auto add = [&](uint32_t node, Rgba8 c, float grow) {
        if (node < t.nodes.size()) add_box(t.nodes[node].box, c, grow);
    };
    const bool removed = st.phase == InsertionStep::Phase::Removed ||
                         st.phase == InsertionStep::Phase::Searching ||
                         st.phase == InsertionStep::Phase::Inserted;
    // The candidates popped so far by the search shown, by induced cost.
    if (st.search >= 0) {
        const float span = st.induced_max - st.induced_min;
        for (size_t i = st.candidates_begin; i < st.candidates_end; ++i) {
            const Event& e = r.events[i];
            if (e.type != EventType::CandidatePopped) continue;
            add(e.node,
                viridis(candidate_shade(span > 0.0f ? (e.a - st.induced_min) / span : 0.0f)), 0.0f);
        }
    }
    const DynRemoval& rm = replayer_->removal();
    if (removed) add(rm.detached[std::max(st.search, 0)], kInserting, -1.0f);
    if (s.position > 0 && r.events[s.position - 1].type == EventType::Refit)
        add(r.events[s.position - 1].node, kRefit, 1.0f);
    // The removed node: its box before the removal (the union of its two children's, as the tree
    // is tight).
    if (st.phase == InsertionStep::Phase::Removing)
        add(st.removed, kRemoved, 3.0f);
    else if (removed)
        add_box(merge(t.nodes[rm.detached[0]].box, t.nodes[rm.detached[1]].box), kRemoved, 3.0f);
    // The chosen position last, over the others.
    if (st.phase == InsertionStep::Phase::Inserted) {
        add(st.sibling, kSibling, 0.0f);
        add(st.parent, kParent, 1.5f);
    }
    boxes_.upload(boxes);
}

void ExplorerReplay::draw(const ExplorerState& state, const SceneView& view, uint32_t width,
                          uint32_t height) const {
    if (!replay_shown(state) || !replayer_) return;
    boxes_.draw(view.view_projection(width, height), false);
}

void ExplorerReplay::report(const ExplorerState& state) const {
    const ReplayState& s = state.replay;
    if (!s.rec) return;
    const InsertionRecording& r = *s.rec;
    std::string what = "start";
    if (s.position > 0) {
        const Event& e = r.events[s.position - 1];
        what = event_type_name(e.type);
        if (e.type == EventType::NodeInserted)
            what += " node " + std::to_string(e.node) + " beside " +
                    std::to_string(std::bit_cast<uint32_t>(e.a));
        else if (e.type != EventType::TreeCost)
            what += " node " + std::to_string(e.node);
    }
    std::printf(
        "replay     %zu events (%zu bytes), step %zu: %s, update %llu of %zu, pass %u, cost %.6g\n",
        r.events.size(), r.bytes(), s.position, what.c_str(),
        static_cast<unsigned long long>(s.step.update != SIZE_MAX ? s.step.update + 1
                                                                  : s.step.updates_done),
        r.updates.size(), s.step.pass, s.step.cost);
}

}  // namespace accelscope
