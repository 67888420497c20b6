#include "app/explorer/stepper_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "app/explorer/ray_diagram_builder.h"
#include "core/accel/accel_build.h"
#include "core/accel/structure_kinds.h"
#include "core/accel/traversals.h"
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
    rec->kind = accel.kind();
    rec->traversal = t;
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

StepperController::~StepperController() {
    if (builder_.joinable()) builder_.request_stop();
}

void StepperController::take_built() {
    if (building_.load()) return;
    const std::lock_guard lock(built_mutex_);
    if (!built_.empty()) {
        const StructureKind k = built_.kind();
        AccelBuildParams defaults;
        defaults.kind = k;
        own_[k] = {built_, adapter_of(k).node_table(built_, scene_.size(), cost_of(defaults))};
    }
    built_ = Accel{};
}

StepperController::Target StepperController::structure(StructureKind k,
                                                       const ExplorerState& state) {
    // The active structure, when it is of the kind.
    if (state.active.accel.kind() == k && !state.active.accel.empty())
        return {state.active.accel, state.active.nodes};
    // A BVH traversal needs the active structure to be a BVH (the stepper builds no BVH).
    if (k == StructureKind::Bvh) return {};
    if (const auto it = own_.find(k); it != own_.end()) return it->second;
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
    return {};
}

const NodeTable* StepperController::nodes_of(const TraceRecording& rec) const {
    if (a_.nodes && a_.accel.kind() == rec.kind) return a_.nodes.get();
    if (b_.nodes && b_.accel.kind() == rec.kind) return b_.nodes.get();
    return nullptr;
}

std::string StepperController::init() {
    if (std::string err = boxes_.init(); !err.empty()) return err;
    return lines_.init();
}

bool StepperController::handle_click(ExplorerState& state, const SceneView& view, uint32_t x,
                                     uint32_t y, uint32_t width, uint32_t height) {
    if (!state.stepper.pick_armed) return false;
    pick_pixel(state, view, x, y, width, height);
    return true;
}

void StepperController::pick_pixel(ExplorerState& state, const SceneView& view, uint32_t x,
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

void StepperController::record(ExplorerState& state) {
    StepperState& s = state.stepper;
    const BuiltStructure* active = state.structures.active();
    serial_ = state.structures.active_serial();
    const StructureKind ka = structure_of(s.traversal), kb = structure_of(s.traversal_b);
    // A BVH traversal needs the active structure to be a BVH (the stepper builds no BVH of its
    // own).
    const bool bvh_active = state.active.accel.get<Bvh>() != nullptr;
    const bool bvh_missing =
        !bvh_active && (ka == StructureKind::Bvh || (s.side_by_side && kb == StructureKind::Bvh));
    if (state.active.accel.empty() || !active || bvh_missing ||
        s.source == StepperRaySource::None) {
        s.a.reset();
        s.b.reset();
        s.position = 0;
        s.waiting_for.clear();
        record_pending_ = false;
        return;
    }
    a_ = structure(ka, state);
    b_ = s.side_by_side ? structure(kb, state) : Target{};
    if (a_.accel.empty() || (s.side_by_side && b_.accel.empty())) {
        // Recorded once the background build is done (update()).
        s.waiting_for = structure_name(a_.accel.empty() ? ka : kb);
        s.a.reset();
        s.b.reset();
        record_pending_ = true;
        return;
    }
    s.waiting_for.clear();
    record_pending_ = false;
    s.structure_name = ka == active->kind()
                           ? active->name
                           : std::string(structure_name(ka)) + " of the scene (default parameters)";
    s.a = record_traversal(scene_, a_.accel, s.traversal, s.ray, s.any_hit);
    s.b = s.side_by_side ? record_traversal(scene_, b_.accel, s.traversal_b, s.ray, s.any_hit)
                         : nullptr;
    s.comparison = s.b ? compare_test_sequences(s.a->events, s.b->events) : SequenceComparison{};
    s.position = std::min(s.position, s.end_position());
    s.play_clock = 0.0;
    shown_rec_ = nullptr;  // the overlay shows another recording now
}

void StepperController::update(ExplorerState& state, double dt, bool wait) {
    StepperState& s = state.stepper;
    if (state.commands.take_any(CommandKind::StepperTypedRay)) {
        s.source = StepperRaySource::Typed;
        s.ray = Ray{};
        s.ray.origin = s.typed_origin;
        s.ray.dir = s.typed_dir;
        s.ray.tmin = s.typed_tmin;
        s.ray.tmax = s.typed_tmax;
        s.position = 0;
        record(state);
    }
    if (state.commands.take_any(CommandKind::StepperSecondary) && s.a && s.a->hit.valid()) {
        s.ray = bounce_ray(scene_, s.ray, s.a->hit, s.bounce, kBounceSeed, s.bounce_index);
        s.source = StepperRaySource::Secondary;
        s.position = 0;
        record(state);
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
    if (state.commands.take_any(CommandKind::StepperRetrace) ||
        (s.source != StepperRaySource::None && state.structures.active_serial() != serial_)) {
        record(state);
    }
    if (!s.a) return;
    advance_auto_play(s.playing, s.play_clock, s.speed, dt, s.position, s.end_position());
    // Replayed from the start whenever the position moves: a state is a function of the prefix.
    const size_t ea = stepper_events_a(s), eb = stepper_events_b(s);
    if (ea != shown_a_ || eb != shown_b_ || shown_rec_ != s.a.get() ||
        s.diagram_angle != shown_angle_ || s.diagram_up != shown_up_) {
        shown_a_ = ea;
        shown_b_ = eb;
        shown_rec_ = s.a.get();
        shown_angle_ = s.diagram_angle;
        shown_up_ = s.diagram_up;
        s.state_a = replay_trace(s.a->events, ea, s.ray);
        s.state_b = s.b ? replay_trace(s.b->events, eb, s.ray) : TraceState{};
        rebuild_overlay(state);
    }
}

void StepperController::rebuild_overlay(ExplorerState& state) {
    using namespace stepper_colors;
    StepperState& s = state.stepper;
    std::vector<BoxInstance> boxes;
    const auto box_of = [&](const TraceRecording& rec, uint32_t node, Rgba8 c) {
        if (const NodeTable* t = nodes_of(rec))
            if (const std::optional<Aabb> b = t->event_box(node))
                boxes.push_back({b->min, b->max, c});
    };
    const auto add = [&](uint32_t node, Rgba8 c) { box_of(*s.a, node, c); };
    const TraceState& st = s.state_a;
    for (uint32_t n : st.visited) add(n, kVisited);
    // A traversal that tests no box per node (the kd-tree's and the grid's): the nodes (voxels,
    // cells) entered so far are the visited ones.
    if (!traversal_row(s.a->traversal).box_tests) {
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
    // An inner node's split plane (a kd-tree's), clipped to its voxel: a flat box.
    if (const NodeTable* t = nodes_of(*s.a))
        if (const std::optional<Aabb> plane = t->split_plane(st.current))
            boxes.push_back({plane->min, plane->max, kPlane});
    boxes_.upload(boxes);

    lines_.clear();
    const Ray& r = s.ray;
    const float t_end = s.a->hit.valid() ? s.a->hit.t : far_end(r, scene_.bounds);
    s.diagram = make_ray_diagram(s, boxes, t_end, far_end(r, scene_.bounds));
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

void StepperController::draw(const ExplorerState& state, const SceneView& view, uint32_t width,
                             uint32_t height) const {
    if (!stepper_shown(state)) return;
    const glm::mat4 vp = view.view_projection(width, height);
    boxes_.draw(vp, false);
    lines_.draw(vp);
}

void StepperController::report(const ExplorerState& state) const {
    const StepperState& s = state.stepper;
    if (!s.a) return;
    const TraceState& st = s.state_a;
    std::printf(
        "stepper    %s, event %zu of %zu: node %u (%s), %llu steps, %llu box tests, %llu prim "
        "tests",
        traversal_name(s.a->traversal), st.applied, s.a->events.size(), st.current,
        st.current == kInvalidId ? "-" : visit_state_name(st.state),
        static_cast<unsigned long long>(st.steps), static_cast<unsigned long long>(st.box_tests),
        static_cast<unsigned long long>(st.prim_tests));
    if (st.hit_prim != kInvalidId)
        std::printf(", hit prim %u t %.6g", st.hit_prim, double(st.hit_t));
    std::printf("\n");
    // The recorded streams, to compare runs (a lesson reopened records the same events).
    const auto checksum = [](const std::vector<Event>& events) {
        uint64_t h = 1469598103934665603ull;  // FNV-1a over the events' bytes
        for (const Event& e : events) {
            const auto* b = reinterpret_cast<const unsigned char*>(&e);
            for (size_t i = 0; i < sizeof e; ++i) h = (h ^ b[i]) * 1099511628211ull;
        }
        return static_cast<unsigned long long>(h);
    };
    std::printf("recording  %zu events, checksum %016llx", s.a->events.size(),
                checksum(s.a->events));
    if (s.b) std::printf("; %zu, checksum %016llx", s.b->events.size(), checksum(s.b->events));
    std::printf("; ray (%.9g, %.9g, %.9g) dir (%.9g, %.9g, %.9g)\n", s.ray.origin.x, s.ray.origin.y,
                s.ray.origin.z, s.ray.dir.x, s.ray.dir.y, s.ray.dir.z);
    if (s.b)
        std::printf(
            "compare    %s vs %s: test sequences %s (%zu / %zu tests), steps %llu vs %llu\n",
            traversal_name(s.a->traversal), traversal_name(s.b->traversal),
            s.comparison.identical ? "identical" : "differ", s.comparison.tests_a,
            s.comparison.tests_b, static_cast<unsigned long long>(s.comparison.steps_a),
            static_cast<unsigned long long>(s.comparison.steps_b));
}

}  // namespace accelscope
