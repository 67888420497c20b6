#include "ui/build_controller.h"

#include <chrono>
#include <cstdio>

#include "ui/build_structure.h"

namespace accelscope {

namespace {

bool same_cost(const SahCost& a, const SahCost& b) { return a.kt == b.kt && a.ki == b.ki; }

bool same_params(const BvhBuildParams& a, const BvhBuildParams& b) {
    return a.builder == b.builder && same_cost(a.cost, b.cost) && a.max_leaf == b.max_leaf &&
           a.min_leaf == b.min_leaf && a.bins == b.bins && a.max_depth == b.max_depth &&
           a.parallel == b.parallel;
}

bool same_params(const KdBuildParams& a, const KdBuildParams& b) {
    return same_cost(a.cost, b.cost) && a.empty_bonus == b.empty_bonus &&
           a.max_depth == b.max_depth && a.min_leaf == b.min_leaf && a.ropes == b.ropes;
}

bool same_params(const GridBuildParams& a, const GridBuildParams& b) {
    return a.lambda == b.lambda && a.exact_overlap == b.exact_overlap &&
           a.max_resolution == b.max_resolution && a.parallel == b.parallel;
}

// Only the parameters of the kind built count (another kind's edits do not rebuild).
bool same_params(const AccelBuildParams& a, const AccelBuildParams& b) {
    if (a.kind != b.kind) return false;
    switch (a.kind) {
        case StructureKind::Bvh:
            return same_params(a.bvh, b.bvh);
        case StructureKind::Kdtree:
            return same_params(a.kd, b.kd);
        case StructureKind::Grid:
            return same_params(a.grid, b.grid);
    }
    return true;
}

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f s", s);
    return buf;
}

std::string built_text(const BuiltStructure& s) {
    return "built " + s.name + " in " + seconds_text(s.seconds) + ", " +
           std::to_string(s.summary.nodes) + (s.kind == StructureKind::Grid ? " cells" : " nodes");
}

}  // namespace

void BuildController::build_now(ExplorerState& state, const AccelBuildParams& params) {
    const BuiltStructure& added = state.structures.add(build_structure(scene_, params));
    state.log.info(built_text(added));
    sync_active(state);
}

void BuildController::start(ExplorerState& state, const AccelBuildParams& params,
                            bool replace_active) {
    if (job_.running())
        state.log.info(structure_title(job_.params()) +
                       " build cancelled: replaced by a new build");
    job_.start(scene_, params);
    replace_active_ = replace_active;
    replace_serial_ = state.structures.active_serial();
}

void BuildController::take_outcome(ExplorerState& state) {
    std::optional<BuildOutcome> out = job_.take_outcome();
    if (!out) return;
    const std::string what = structure_title(out->structure.build_params());
    if (out->cancelled) {
        state.log.info(what + " build cancelled after " + seconds_text(out->seconds));
        return;
    }
    if (out->structure.empty()) {
        state.log.error(what + " build gave an empty structure (no triangles)");
        return;
    }
    const BuiltStructure& s =
        replace_active_ ? state.structures.replace(replace_serial_, std::move(out->structure))
                        : state.structures.add(std::move(out->structure));
    state.log.info(built_text(s) + (replace_active_ ? " (auto-rebuild)" : ""));
}

bool BuildController::sync_active(ExplorerState& state) {
    const uint32_t serial = state.structures.active_serial();
    if (serial == synced_serial_) return false;
    synced_serial_ = serial;
    const BuiltStructure* a = state.structures.active();
    const bool bvh = a && a->kind == StructureKind::Bvh;
    state.has_bvh = bvh;
    state.built_params = bvh ? a->params : BvhBuildParams{};
    state.stats = bvh ? a->stats : BvhStats{};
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
        if (validate(next_build_params(state)).empty())
            start(state, next_build_params(state), false);
    }
    const AccelBuildParams params = next_build_params(state);
    if (!params_seen_ || !same_params(last_params_, params)) {
        if (params_seen_ && state.auto_rebuild) {
            change_pending_ = true;
            changed_at_ = now;
        }
        last_params_ = params;
        params_seen_ = true;
    }
    if (!state.auto_rebuild) change_pending_ = false;
    if (change_pending_ && now - changed_at_ >= kAutoRebuildDelay) {
        change_pending_ = false;
        if (validate(params).empty()) start(state, params, true);
    }
    take_outcome(state);
    state.build_running = job_.running();
    state.build_progress = float(job_.progress());
    state.rebuild_pending = change_pending_;
    return sync_active(state);
}

}  // namespace accelscope
