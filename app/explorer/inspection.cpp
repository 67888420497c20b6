#include "app/explorer/inspection.h"

#include <algorithm>
#include <cstdio>

#include "core/accel/structure_kinds.h"
#include "core/accel/traversals.h"

namespace accelscope {

std::string Inspection::init() { return image_.init(); }

void Inspection::follow_active(ExplorerState& state, SceneView& view) {
    const uint32_t serial = state.structures.active_serial();
    if (serial == serial_) return;
    serial_ = serial;
    job_.cancel();  // its image shows the previous structure
    have_image_ = false;
    state.selection = Selection{};
    state.active = ActiveStructure{};
    const BuiltStructure* active = state.structures.active();
    BoxOverlay& boxes = view.boxes();
    if (!active || active->empty()) {
        boxes.set_nodes({});
        state.view_status.tree_depth = 0;
        return;
    }
    state.active.accel = active->accel;
    state.active.nodes =
        adapter_of(active->kind()).node_table(active->accel, scene_.size(), active->cost());
    const NodeTable& nodes = *state.active.nodes;
    boxes.set_nodes(nodes.overlay(), nodes.overlay_by_count()
                                         ? std::optional(BoxColorMode::PrimCount)
                                         : std::nullopt);
    state.view_status.tree_depth = boxes.tree_depth();
    if (initial_node_ != kInvalidId) {
        if (nodes.has(initial_node_)) {
            state.selection.node = initial_node_;
            state.selection.reveal = true;
        } else {
            std::fprintf(stderr, "--select-node %u: %s has %zu %ss, none selected\n", initial_node_,
                         active->name.c_str(), nodes.size(), nodes.node_word());
        }
        initial_node_ = kInvalidId;
    }
}

void Inspection::update(ExplorerState& state, SceneView& view, uint32_t width, uint32_t height,
                        bool wait_for_image) {
    follow_active(state, view);
    if (!has_selection(state.active, state.selection)) state.selection.node = kInvalidId;
    view.boxes().highlight(state.selection.node);

    ViewStatus& status = state.view_status;
    if (!state.view.raytrace || state.active.accel.empty() || width == 0 || height == 0) {
        job_.cancel();
        have_image_ = false;
        status.raytrace_running = false;
        status.raytrace_gpu = false;
        status.gpu_upload_seconds = -1.0;
        return;
    }
    RenderSettings settings;
    settings.mode = state.view.raytrace_mode;
    settings.width = width;
    settings.height = height;
    settings.camera = view.camera().camera();
    const StructureKind kind = state.active.accel.kind();
    follow_speeds(state, settings);
    const std::string& tracer = state.view.raytrace_traversal;
    settings.traversal = parse_traversal(kind, tracer).value_or(default_traversal(kind));
    settings.legend = false;  // the View panel draws the colour bar
    status.raytrace_kind = kind;
    status.external_tracers = GpuView::names(kind);
    for (std::string& name : EmbreeTracers::names()) status.external_tracers.push_back(name);
    status.raytrace_note.clear();
    status.raytrace_info.clear();
    status.raytrace_gpu = false;
    status.raytrace_difference.clear();
    status.gpu_upload_seconds = -1.0;
    if (const std::optional<GpuTraceRequest> gpu = GpuView::request_of(kind, tracer)) {
        if (update_gpu(state, settings, *gpu, wait_for_image)) return;
    } else {
        gpu_.reset();
    }
    // An Embree tracer traces the picture modes; heatmaps count our traversals' tests, so they
    // are traced with the kind's default traversal and the panel says so.
    std::shared_ptr<const ExternalTracer> external;
    if (EmbreeTracers::is_name(tracer)) {
        if (is_heatmap(settings.mode)) {
            status.raytrace_note = "Embree reports no test counts: this heatmap is traced with " +
                                   std::string(traversal_name(settings.traversal));
        } else {
            const bool was_built = embree_.built();
            std::string error;
            external = embree_.get(tracer, error);
            if (!external) {
                status.raytrace_note = error;
                if (error != last_embree_error_) state.log.error(error);
                last_embree_error_ = error;
            } else if (!was_built) {
                char line[96];
                std::snprintf(line, sizeof line, "built the Embree scene in %.3f s",
                              embree_.build_seconds());
                state.log.info(line);
            }
        }
    }
    // A new ISA traces the same image faster or slower: render again to measure it.
    if (state.view.raytrace_isa != isa_) {
        isa_ = state.view.raytrace_isa;
        force_isa(isa_);  // the panel offers only what the CPU supports
        job_.cancel();
    }
    if (job_.request(scene_, state.active.accel, settings, external)) {
        kernel_ = external ? external->kernel() : traversal_kernel(settings.traversal);
        tracer_ = external ? tracer : traversal_name(settings.traversal);
    }
    if (wait_for_image) job_.wait();
    // Progressive passes replace each other as they finish; headless runs wait for the full one.
    if (std::optional<RaytracePass> done = job_.take())
        show(state, std::move(*done), kernel_, tracer_);
    status.raytrace_running = job_.running();
    status.raytrace_progress = job_.progress();
}

void Inspection::show(ExplorerState& state, RaytracePass pass, const std::string& kernel,
                      const std::string& tracer) {
    ViewStatus& status = state.view_status;
    image_.upload(pass.result.image);
    have_image_ = true;
    status.raytrace_scale = pass.result.heatmap_scale;
    status.raytrace_pass_scale = pass.scale;
    status.raytrace_kernel = kernel;
    status.raytrace_mrays =
        pass.result.seconds > 0.0 ? double(pass.result.rays) / pass.result.seconds * 1e-6 : 0.0;
    if (pass.scale != 1) return;
    // The full pass: this tracer's row of the speed table.
    std::vector<TracerSpeed>& table = status.tracer_speeds;
    auto row = std::find_if(table.begin(), table.end(),
                            [&](const TracerSpeed& r) { return r.tracer == tracer; });
    if (row == table.end()) row = table.insert(table.end(), TracerSpeed{tracer, {}, 0.0});
    row->kernel = kernel;
    row->mrays = status.raytrace_mrays;
}

void Inspection::follow_speeds(ExplorerState& state, const RenderSettings& settings) {
    ViewStatus& status = state.view_status;
    RenderSettings view = settings;
    view.traversal = speeds_view_.traversal;  // the table compares tracers
    if (!same_image(view, speeds_view_) || state.active.accel.data() != speeds_of_) {
        status.tracer_speeds.clear();
        speeds_view_ = view;
        speeds_of_ = state.active.accel.data();
    }
    std::string& chosen = state.view.raytrace_traversal;
    if (state.view.time_tracers) {
        state.view.time_tracers = false;
        const StructureKind kind = state.active.accel.kind();
        to_time_.clear();
        for (Traversal t : traversals_of(kind)) to_time_.emplace_back(traversal_name(t));
        for (std::string& name : GpuView::names(kind)) to_time_.push_back(std::move(name));
        for (std::string& name : EmbreeTracers::names()) to_time_.push_back(std::move(name));
        time_restore_ = chosen;
        frames_timed_ = 0;
        chosen = to_time_.front();
    } else if (!to_time_.empty() && frames_timed_++ > 0 && have_image_ &&
               !status.raytrace_running && status.raytrace_pass_scale == 1) {
        // The last frame finished this tracer's full pass (or had nothing new to trace: a
        // tracer that fell back to another's image), so the table has it: the next one.
        to_time_.erase(to_time_.begin());
        frames_timed_ = 0;
        chosen = to_time_.empty() ? time_restore_ : to_time_.front();
    }
    status.tracers_to_time = to_time_.size();
}

bool Inspection::update_gpu(ExplorerState& state, RenderSettings settings,
                            const GpuTraceRequest& request, bool wait_for_image) {
    ViewStatus& status = state.view_status;
    settings.traversal = request.traversal;
    gpu_.set_difference(state.view.raytrace_difference);
    std::string error;
    std::optional<RaytracePass> pass =
        gpu_.update(state.active.accel, settings, request, wait_for_image, state.log, error);
    if (!error.empty()) {
        // The CPU traces instead; the panel and the log say why (the log once).
        status.raytrace_note = error + "; traced on the CPU instead";
        if (error != last_gpu_error_) state.log.error(error);
        last_gpu_error_ = error;
        gpu_.reset();
        return false;
    }
    job_.cancel();  // a CPU render of an earlier request must not replace the GPU's image
    if (pass) show(state, std::move(*pass), gpu_.kernel(), state.view.raytrace_traversal);
    status.raytrace_info = gpu_.info();
    status.raytrace_gpu = true;
    status.gpu_upload_seconds = gpu_.upload_seconds();
    if (const HitDifference* d = gpu_.difference()) {
        char line[200];
        std::snprintf(line, sizeof line,
                      "against the CPU's %s: %llu of %zu pixels hit another primitive, %llu "
                      "differ in t by more than %g (relative)",
                      gpu_.compared_with(), static_cast<unsigned long long>(d->prim_mismatches),
                      d->mismatch.size(), static_cast<unsigned long long>(d->t_mismatches),
                      double(d->t_rel_eps));
        status.raytrace_difference = line;
    }
    status.raytrace_running = !gpu_.done();
    status.raytrace_progress = gpu_.done() ? 1.0 : 0.5;
    return true;
}

bool Inspection::mismatch_at(const ExplorerState& state, uint32_t x, uint32_t y, uint32_t width,
                             uint32_t height) const {
    return state.view.raytrace && state.view_status.raytrace_gpu &&
           state.view.raytrace_difference && gpu_.mismatch_at(x, y, width, height);
}

uint32_t Inspection::pick(ExplorerState& state, const SceneView& view, uint32_t x, uint32_t y,
                          uint32_t width, uint32_t height) const {
    const Accel& a = state.active.accel;
    if (a.empty() || !state.active.nodes || x >= width || y >= height) return kInvalidId;
    // The primary ray the CPU renderer traces through that pixel.
    const Ray ray = view.camera().camera().primary_ray(x, y, width, height);
    Hit hit;
    uint32_t node = kInvalidId;
    if (intersect_closest(a, default_traversal(a.kind()), scene_.triangles.data(), ray, hit))
        node = state.active.nodes->pick(ray, hit);
    state.selection.node = node;
    state.selection.reveal = node != kInvalidId;
    return node;
}

void Inspection::draw(const ExplorerState& state, const SceneView& view, uint32_t width,
                      uint32_t height) const {
    ViewSettings settings = state.view.view;
    if (stepper_shown(state) && state.stepper.hide_structure_boxes) settings.show_boxes = false;
    if (replay_shown(state) && state.replay.hide_structure_boxes) settings.show_boxes = false;
    if (replay_shown(state) && state.replay.incremental())
        settings.show_mesh = false;  // drawn by the replay
    if (state.view.raytrace && have_image_) {
        image_.draw(width, height);
        view.draw_boxes_over(width, height, settings);
    } else {
        view.draw(width, height, settings);
    }
}

void Inspection::report(const ExplorerState& state) const {
    if (has_selection(state.active, state.selection))
        std::printf("selected   %s\n",
                    state.active.nodes->report_line(state.selection.node).c_str());
    if (!state.view.raytrace) return;
    const ViewStatus& st = state.view_status;
    if (have_image_)
        std::printf("raytraced  %s, image shown, kernel %s, %.2f Mrays/s\n",
                    render_mode_name(state.view.raytrace_mode), st.raytrace_kernel.c_str(),
                    st.raytrace_mrays);
    else
        std::printf("raytraced  %s, no image yet\n", render_mode_name(state.view.raytrace_mode));
    if (!st.raytrace_note.empty()) std::printf("tracer     %s\n", st.raytrace_note.c_str());
    if (!st.raytrace_difference.empty())
        std::printf("difference %s\n", st.raytrace_difference.c_str());
    for (const TracerSpeed& r : st.tracer_speeds)
        std::printf("tracer     %-16s %8.2f Mrays/s  kernel %s\n", r.tracer.c_str(), r.mrays,
                    r.kernel.c_str());
}

}  // namespace accelscope
