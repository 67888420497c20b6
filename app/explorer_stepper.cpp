#include "app/explorer_stepper.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "app/view_click.h"
#include "core/accel/accel_build.h"
#include "core/kdtree/kd_stats.h"
#include "core/observer/event_names.h"
#include "core/observer/event_recorder.h"
#include "core/render/camera.h"
#include "ui/auto_play.h"
#include "ui/stepper_colors.h"

namespace accelscope {

namespace {

constexpr uint32_t kBounceSeed = 1234;  // as make_diffuse_rays' default: the bench's diffuse rays

std::shared_ptr<const TraceRecording> record_traversal(const Scene& scene, const Accel& accel,
                                                       Traversal t, const Ray& ray, bool any_hit) {
    auto rec = std::make_shared<TraceRecording>();
    rec->kind = accel.kind;
    rec->traversal = traversal_name(t);
    EventRecorder recorder;
    const Triangle* tris = scene.triangles.data();
    if (any_hit) {
        // The primitive that stopped the traversal is the last one tested (and it hit).
        if (intersect_any(accel, t, tris, ray, recorder) && !recorder.events.empty()) {
            rec->hit.prim = recorder.events.back().node;
            rec->hit.t = recorder.events.back().a;
        }
    } else {
        intersect_closest(accel, t, tris, ray, rec->hit, recorder);
    }
    rec->events = std::move(recorder.events);
    return rec;
}

// Where the ray leaves the scene box (the far end drawn for an unbounded interval).
float far_end(const Ray& ray, const Aabb& bounds) {
    const RayBoxPrecomp rb(ray);
    float t0, t1;
    if (intersect_box(rb, bounds.min, bounds.max, ray.tmin, ray.tmax, t0, t1)) return t1;
    return std::max(ray.tmin, 0.0f) +
           glm::length(bounds.extent()) / std::max(glm::length(ray.dir), 1e-30f);
}

}  // namespace

ExplorerStepper::~ExplorerStepper() {
    if (builder_.joinable()) builder_.request_stop();
}

void ExplorerStepper::take_built() {
    if (building_.load()) return;
    const std::lock_guard lock(built_mutex_);
    if (built_.kd && !built_.kd->nodes.empty()) {
        kd_ = std::move(built_.kd);
        kd_adopted_ = false;
        kd_voxels_ = kd_->voxels.size() == kd_->nodes.size() ? kd_->voxels : kd_voxels(*kd_);
    }
    if (built_.grid && !built_.grid->empty()) {
        grid_ = std::move(built_.grid);
        grid_adopted_ = false;
    }
    built_ = Accel{};
}

Accel ExplorerStepper::structure(StructureKind k, const ExplorerState& state) {
    // The active structure, when it is of the kind (a kd-tree or grid active is stepped through
    // itself; its voxels are the state's lookups).
    if (k != StructureKind::Bvh && state.accel.kind == k && !state.accel.empty()) {
        if (k == StructureKind::Kdtree && state.kd_index) {
            kd_ = state.accel.kd;
            kd_voxels_ = state.kd_index->voxels;
            kd_adopted_ = true;
        }
        if (k == StructureKind::Grid) {
            grid_ = state.accel.grid;
            grid_adopted_ = true;
        }
        return state.accel;
    }
    // An adopted structure no longer active: the stepper's own (default parameters) replaces it.
    if (kd_adopted_ && kd_ != state.accel.kd) {
        kd_.reset();
        kd_voxels_.clear();
        kd_adopted_ = false;
    }
    if (grid_adopted_ && grid_ != state.accel.grid) {
        grid_.reset();
        grid_adopted_ = false;
    }
    switch (k) {
        case StructureKind::Bvh:
            return Accel{k, state.tree, {}, {}};
        case StructureKind::Kdtree:
            if (kd_) return Accel{k, {}, kd_, {}};
            break;
        case StructureKind::Grid:
            if (grid_) return Accel{k, {}, {}, grid_};
            break;
    }
    if (!building_.load()) {
        if (builder_.joinable()) builder_.join();
        building_ = true;
        builder_ = std::jthread([this, k](std::stop_token stop) {
            AccelBuildParams p;
            p.kind = k;
            JobControl job;
            job.stop = stop;
            Accel a = build_accel(scene_, p, job);
            {
                const std::lock_guard lock(built_mutex_);
                built_ = std::move(a);
            }
            building_ = false;
        });
    }
    return Accel{k, {}, {}, {}};
}

std::optional<Aabb> ExplorerStepper::node_box(StructureKind k, uint32_t node,
                                              const ExplorerState& state) const {
    switch (k) {
        case StructureKind::Bvh:
            if (state.tree && node < state.tree->nodes.size()) return state.tree->nodes[node].box();
            break;
        case StructureKind::Kdtree:
            if (node < kd_voxels_.size()) return kd_voxels_[node];
            break;
        case StructureKind::Grid:
            if (!grid_) break;
            if (node == kGridBoundsNode) return grid_->bounds;
            if (node < grid_->cell_count()) return grid_->cell_box(node);
            break;
    }
    return std::nullopt;
}

std::string ExplorerStepper::init() {
    if (std::string err = boxes_.init(); !err.empty()) return err;
    return lines_.init();
}

bool ExplorerStepper::handle_click(ExplorerState& state, const SceneView& view, uint32_t width,
                                   uint32_t height) {
    if (!state.stepper.pick_armed) return false;
    uint32_t x, y;
    if (!view_clicked(width, height, x, y)) return false;
    pick_pixel(state, view, x, y, width, height);
    return true;
}

void ExplorerStepper::pick_pixel(ExplorerState& state, const SceneView& view, uint32_t x,
                                 uint32_t y, uint32_t width, uint32_t height) {
    StepperState& s = state.stepper;
    s.pick_armed = false;
    s.source = StepperRaySource::Pixel;
    s.pixel_x = x;
    s.pixel_y = y;
    // The ray the CPU renderer traces through that pixel (and picking uses).
    s.ray = CameraRays(view.camera().camera(), width, height)(x, y);
    s.position = 0;
    record(state);
}

void ExplorerStepper::record(ExplorerState& state) {
    StepperState& s = state.stepper;
    const BuiltStructure* active = state.structures.active();
    serial_ = state.structures.active_serial();
    const StructureKind ka = structure_of(s.traversal), kb = structure_of(s.traversal_b);
    // A BVH traversal needs the active structure to be a BVH (the stepper builds no BVH of its
    // own).
    const bool bvh_missing =
        !state.tree && (ka == StructureKind::Bvh || (s.side_by_side && kb == StructureKind::Bvh));
    if (state.accel.empty() || !active || bvh_missing || s.source == StepperRaySource::None) {
        s.a.reset();
        s.b.reset();
        s.position = 0;
        s.waiting_for.clear();
        record_pending_ = false;
        return;
    }
    const Accel a = structure(ka, state);
    const Accel b = s.side_by_side ? structure(kb, state) : Accel{};
    if (a.empty() || (s.side_by_side && b.empty())) {
        // Recorded once the background build is done (update()).
        s.waiting_for = structure_name(a.empty() ? ka : kb);
        s.a.reset();
        s.b.reset();
        record_pending_ = true;
        return;
    }
    s.waiting_for.clear();
    record_pending_ = false;
    s.structure_name = ka == active->kind
                           ? active->name
                           : std::string(structure_name(ka)) + " of the scene (default parameters)";
    s.a = record_traversal(scene_, a, s.traversal, s.ray, s.any_hit);
    s.b = s.side_by_side ? record_traversal(scene_, b, s.traversal_b, s.ray, s.any_hit) : nullptr;
    s.comparison = s.b ? compare_test_sequences(s.a->events, s.b->events) : SequenceComparison{};
    s.position = std::min(s.position, s.end_position());
    s.play_clock = 0.0;
    shown_rec_ = nullptr;  // the overlay shows another recording now
}

void ExplorerStepper::update(ExplorerState& state, double dt, bool wait) {
    StepperState& s = state.stepper;
    if (s.typed_requested) {
        s.typed_requested = false;
        s.source = StepperRaySource::Typed;
        s.ray = Ray{};
        s.ray.origin = s.typed_origin;
        s.ray.dir = s.typed_dir;
        s.position = 0;
        record(state);
    }
    if (s.secondary_requested) {
        s.secondary_requested = false;
        if (s.a && s.a->hit.valid()) {
            s.ray = bounce_ray(scene_, s.ray, s.a->hit, s.bounce, kBounceSeed, s.bounce_index);
            s.source = StepperRaySource::Secondary;
            s.position = 0;
            record(state);
        }
    }
    // Waiting (headless): build what the traversals need one after the other (a and b may need a
    // kd-tree and a grid), so the frame shows the recording.
    for (int round = 0; round < 3; ++round) {
        if (wait && building_.load() && builder_.joinable()) builder_.join();
        take_built();
        if (!record_pending_ || building_.load()) break;
        record(state);
    }
    // A traversal choice changed, or the active structure was switched or rebuilt.
    if (s.retrace_requested ||
        (s.source != StepperRaySource::None && state.structures.active_serial() != serial_)) {
        s.retrace_requested = false;
        record(state);
    }
    if (!s.a) return;
    advance_auto_play(s.playing, s.play_clock, s.speed, dt, s.position, s.end_position());
    // Replayed from the start whenever the position moves: a state is a function of the prefix.
    const size_t ea = stepper_events_a(s), eb = stepper_events_b(s);
    if (ea != shown_a_ || eb != shown_b_ || shown_rec_ != s.a.get()) {
        shown_a_ = ea;
        shown_b_ = eb;
        shown_rec_ = s.a.get();
        s.state_a = replay_trace(s.a->events, ea, s.ray);
        s.state_b = s.b ? replay_trace(s.b->events, eb, s.ray) : TraceState{};
        rebuild_overlay(state);
    }
}

void ExplorerStepper::rebuild_overlay(const ExplorerState& state) {
    using namespace stepper_colors;
    const StepperState& s = state.stepper;
    std::vector<BoxInstance> boxes;
    const auto box_of = [&](const TraceRecording& rec, uint32_t node, Rgba8 c) {
        if (const std::optional<Aabb> b = node_box(rec.kind, node, state))
            boxes.push_back({b->min, b->max, c});
    };
    const auto add = [&](uint32_t node, Rgba8 c) { box_of(*s.a, node, c); };
    const TraceState& st = s.state_a;
    for (uint32_t n : st.visited) add(n, kVisited);
    if (s.a->kind != StructureKind::Bvh) {
        // The kd-tree and grid traversals test no box per node: the nodes (voxels, cells) entered
        // so far are the visited ones.
        std::vector<uint32_t> entered;
        for (size_t i = 0; i < st.applied; ++i)
            if (s.a->events[i].type == EventType::NodeEnter) entered.push_back(s.a->events[i].node);
        std::sort(entered.begin(), entered.end());
        entered.erase(std::unique(entered.begin(), entered.end()), entered.end());
        for (uint32_t n : entered) add(n, kVisited);
    }
    for (uint32_t n : st.culled) add(n, kCulled);
    for (const StackEntry& e : st.stack) add(e.node, kStacked);
    if (s.b && (s.state_b.current != st.current || s.b->kind != s.a->kind))
        box_of(*s.b, s.state_b.current, kOther);
    add(st.current, kCurrent);
    // A kd inner node: its split plane, clipped to its voxel (a flat box).
    if (s.a->kind == StructureKind::Kdtree && kd_ && st.current < kd_->nodes.size() &&
        !kd_->nodes[st.current].is_leaf() && st.current < kd_voxels_.size()) {
        const KdNode& n = kd_->nodes[st.current];
        Aabb plane = kd_voxels_[st.current];
        plane.min[int(n.axis())] = plane.max[int(n.axis())] = n.split();
        boxes.push_back({plane.min, plane.max, kPlane});
    }
    boxes_.upload(boxes);

    lines_.clear();
    const Ray& r = s.ray;
    const float t_end = s.a->hit.valid() ? s.a->hit.t : far_end(r, scene_.bounds);
    const float t0 = std::max(r.tmin, 0.0f);
    lines_.add(r.origin + t0 * r.dir, r.origin + t_end * r.dir, kRay);
    const float seg_hi = std::isfinite(st.t_max) ? st.t_max : far_end(r, scene_.bounds);
    const float seg_lo = std::max(st.t_min, 0.0f);
    if (seg_hi > seg_lo) lines_.add(r.origin + seg_lo * r.dir, r.origin + seg_hi * r.dir, kSegment);
    if (st.hit_prim != kInvalidId)
        lines_.add_cross(r.origin + st.hit_t * r.dir, 0.01f * glm::length(scene_.bounds.extent()),
                         kHit);
    lines_.upload();
}

void ExplorerStepper::draw(const ExplorerState& state, const SceneView& view, uint32_t width,
                           uint32_t height) const {
    if (!stepper_shown(state)) return;
    const glm::mat4 vp = view.view_projection(width, height);
    boxes_.draw(vp, false);
    lines_.draw(vp);
}

void ExplorerStepper::report(const ExplorerState& state) const {
    const StepperState& s = state.stepper;
    if (!s.a) return;
    const TraceState& st = s.state_a;
    std::printf(
        "stepper    %s, event %zu of %zu: node %u (%s), %llu steps, %llu box tests, %llu prim "
        "tests",
        s.a->traversal.c_str(), st.applied, s.a->events.size(), st.current,
        st.current == kInvalidId ? "-" : visit_state_name(st.state),
        static_cast<unsigned long long>(st.steps), static_cast<unsigned long long>(st.box_tests),
        static_cast<unsigned long long>(st.prim_tests));
    if (st.hit_prim != kInvalidId)
        std::printf(", hit prim %u t %.6g", st.hit_prim, double(st.hit_t));
    std::printf("\n");
    if (s.b)
        std::printf(
            "compare    %s vs %s: test sequences %s (%zu / %zu tests), steps %llu vs %llu\n",
            s.a->traversal.c_str(), s.b->traversal.c_str(),
            s.comparison.identical ? "identical" : "differ", s.comparison.tests_a,
            s.comparison.tests_b, static_cast<unsigned long long>(s.comparison.steps_a),
            static_cast<unsigned long long>(s.comparison.steps_b));
}

}  // namespace accelscope
