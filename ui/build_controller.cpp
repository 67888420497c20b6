#include "ui/build_controller.h"

#include "core/bvh/build.h"

#include <chrono>
#include <cstdio>

namespace accelscope {

namespace {

bool same_params(const BvhBuildParams& a, const BvhBuildParams& b) {
    return a.builder == b.builder && a.cost.kt == b.cost.kt && a.cost.ki == b.cost.ki &&
           a.max_leaf == b.max_leaf && a.min_leaf == b.min_leaf && a.bins == b.bins &&
           a.max_depth == b.max_depth && a.parallel == b.parallel;
}

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f s", s);
    return buf;
}

}  // namespace

void BuildController::build_now(ExplorerState& state, const BvhBuildParams& params) {
    const auto t0 = Clock::now();
    BuiltStructure s;
    s.params = params;
    s.bvh = build_bvh(scene_, params);
    s.stats = compute_stats(s.bvh, params.cost);
    s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const BuiltStructure& added = state.structures.add(std::move(s));
    state.log.info("built " + added.name + " in " + seconds_text(added.seconds) + ", " +
                   std::to_string(added.stats.nodes) + " nodes");
    sync_active(state);
}

void BuildController::start(ExplorerState& state, const BvhBuildParams& params, bool replace_active) {
    if (job_.running()) state.log.info(std::string("BVH ") + builder_name(job_.params().builder) +
                                       " build cancelled: replaced by a new build");
    job_.start(scene_, params);
    replace_active_ = replace_active;
    replace_serial_ = state.structures.active_serial();
}

void BuildController::take_outcome(ExplorerState& state) {
    std::optional<BuildOutcome> out = job_.take_outcome();
    if (!out) return;
    const std::string what = std::string("BVH ") + builder_name(out->structure.params.builder);
    if (out->cancelled) {
        state.log.info(what + " build cancelled after " + seconds_text(out->seconds));
        return;
    }
    if (out->structure.bvh.empty()) {
        state.log.error(what + " build gave an empty tree (no triangles)");
        return;
    }
    const BuiltStructure& s = replace_active_ ? state.structures.replace(replace_serial_, std::move(out->structure))
                                              : state.structures.add(std::move(out->structure));
    state.log.info("built " + s.name + " in " + seconds_text(s.seconds) + ", " +
                   std::to_string(s.stats.nodes) + " nodes" + (replace_active_ ? " (auto-rebuild)" : ""));
}

bool BuildController::sync_active(ExplorerState& state) {
    const uint32_t serial = state.structures.active_serial();
    if (serial == synced_serial_) return false;
    synced_serial_ = serial;
    const BuiltStructure* a = state.structures.active();
    state.has_bvh = a != nullptr;
    state.built_params = a ? a->params : BvhBuildParams{};
    state.stats = a ? a->stats : BvhStats{};
    state.build_seconds = a ? a->seconds : 0.0;
    return true;
}

bool BuildController::update(ExplorerState& state, Clock::time_point now) {
    if (state.cancel_requested) {
        state.cancel_requested = false;
        job_.cancel();
        change_pending_ = false;
    }
    if (state.build_requested) {
        state.build_requested = false;
        change_pending_ = false;
        if (validate(state.params).empty()) start(state, state.params, false);
    }
    if (!params_seen_ || !same_params(last_params_, state.params)) {
        if (params_seen_ && state.auto_rebuild) {
            change_pending_ = true;
            changed_at_ = now;
        }
        last_params_ = state.params;
        params_seen_ = true;
    }
    if (!state.auto_rebuild) change_pending_ = false;
    if (change_pending_ && now - changed_at_ >= kAutoRebuildDelay) {
        change_pending_ = false;
        if (validate(state.params).empty()) start(state, state.params, true);
    }
    take_outcome(state);
    state.build_running = job_.running();
    state.build_progress = float(job_.progress());
    state.rebuild_pending = change_pending_;
    return sync_active(state);
}

}  // namespace accelscope
