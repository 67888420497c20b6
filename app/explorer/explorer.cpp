// The explorer's frame loop: set-up (settings, scene, GL context, the state and the structures
// asked for), then each frame the panels, the commands they pushed, the controllers, the 3D view
// drawn into its rectangle, and at the end the report and the settings.
#include "app/explorer/explorer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "app/cli/cli_common.h"
#include "app/explorer/explorer_panels.h"
#include "app/explorer/explorer_state.h"
#include "app/explorer/key_latch.h"
#include "app/explorer/lesson.h"
#include "app/explorer/scene_loader.h"
#include "app/explorer/session.h"
#include "app/explorer/settings.h"
#include "app/explorer/view_input.h"
#include "app/write_png.h"
#include "assets/load_scene.h"
#include "assets/procedural.h"
#include "core/accel/structure_kinds.h"
#include "core/bvh/build/builders.h"
#include "core/simd/isa.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/gl_debug.h"
#include "render/offscreen_target.h"
#include "render/readback.h"
#include "ui/imgui_include.h"
#include "ui/imgui_layer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace accelscope {

namespace {

using Clock = std::chrono::steady_clock;

// Files dropped onto the window since the last frame (GLFW drop callback, main thread).
std::vector<std::string> g_dropped;

void on_drop(GLFWwindow*, int count, const char** paths) {
    for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
}

// How a spec is remembered (recent list, last scene): a file path made absolute, so it still
// names the file from another working directory; procedural specs and "" as they are.
std::string remembered_spec(const std::string& spec) {
    if (spec.empty() || spec.rfind("procedural:", 0) == 0) return spec;
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(spec, ec);
    return ec ? spec : abs.lexically_normal().string();
}

bool save_screenshot(const std::string& path, uint32_t width, uint32_t height) {
    const Image img = read_framebuffer(width, height);
    if (const std::string err = write_png(path, img); !err.empty()) {
        std::cerr << err << "\n";
        return false;
    }
    std::printf("screenshot %s (%u x %u)\n", path.c_str(), width, height);
    return true;
}

// Frame times of a run: the first (shader compile and JIT on llvmpipe) apart from the rest.
struct FrameTimes {
    double sum = 0.0, min = 1e30, max = 0.0, first = 0.0;
    uint32_t timed = 0, drawn = 0;
    void add(double ms) {
        if (drawn++ == 0) {
            first = ms;
            return;
        }
        sum += ms;
        min = std::min(min, ms);
        max = std::max(max, ms);
        ++timed;
    }
};

// Everything with GL objects, destroyed before the context (declared last, destroyed first).
struct Gpu {
    std::unique_ptr<WindowContext> window;
    std::unique_ptr<HeadlessContext> headless;
    std::unique_ptr<GlDebugCounter> debug;
    std::unique_ptr<OffscreenTarget> target;       // headless: the "window"
    std::unique_ptr<OffscreenTarget> view_target;  // the 3D view, placed into the window
    std::unique_ptr<SceneView> view;
    std::unique_ptr<ImguiLayer> imgui;

    ~Gpu() {
        imgui.reset();
        view.reset();
        view_target.reset();
        target.reset();
        debug.reset();
    }
};

class Explorer {
  public:
    explicit Explorer(const ExplorerOptions& o) : o_(o) {}
    int run();

  private:
    int start();
    std::unique_ptr<Scene> load_first_scene();
    int create_context();
    void init_state(const Scene& scene);
    void build_first_structures();
    void apply_start_options();
    bool frame(uint32_t index);
    void shortcuts(bool& screenshot);
    void take_scene_load();
    // The session over a newly loaded scene (what refers to the old one goes first); false when
    // it could not start (the run ends).
    bool install_scene(std::unique_ptr<Scene> next);
    // File > Open / Save lesson (app/explorer/lesson.h); errors go to the log.
    void take_lesson_commands();
    void open_lesson(const std::string& file);
    Lesson capture_lesson() const;
    // `view --export` once the stepper's ray (or the replay) is set up, and the panel's export.
    void start_exports();
    void start_options_after_build();
    void draw_view(const ViewRect& rect);
    void report() const;
    // The Cost lab's newest measures of the active structure into the box overlay; the Boxes
    // panel's histogram.
    void apply_cost_lab_measures(SceneView& view);
    void save_settings();

    ExplorerOptions o_;  // a copy: an opened lesson replaces the start options
    std::filesystem::path settings_folder_;
    ExplorerSettings settings_;
    std::string spec_;
    std::string restore_error_;
    std::string ini_path_;
    ExplorerState state_;
    SceneLoader loader_;
    Gpu gpu_;  // after the state: GL objects go before the state's shared structures
    std::unique_ptr<Session> session_;
    FrameTimes times_;
    Clock::time_point last_ = Clock::now();
    uint32_t frames_ = 0;
    uint32_t frames_after_timing_ = 0;  // --time-tracers: frames since the last tracer was timed
    uint64_t measures_shown_ = 0;       // the Cost lab measurement the boxes show
    uint64_t histogram_generation_ = ~uint64_t(0);
    BoxColorMode histogram_mode_ = BoxColorMode::Depth;
    int screenshots_ = 0;
    bool write_failed_ = false;
    bool stepper_pending_ = false, stepper_position_pending_ = false, replay_pending_ = false;
    bool quit_ = false;
    StepExport export_;
    bool export_pending_ = false, export_done_ = false;  // `view --export`
    ViewRect view_rect_;
    // --measure-rebuild: when K_T changed, to what, and the time until the rebuild was shown.
    std::optional<Clock::time_point> rebuild_t0_;
    float rebuild_kt_ = 0.0f;
    double rebuild_seconds_ = -1.0;
};

std::unique_ptr<Scene> Explorer::load_first_scene() {
    // With no SCENE, the last scene shown, when it still loads (else the default).
    spec_ = o_.scene;
    if (spec_.empty() && o_.lesson.empty() && !settings_.last_scene.empty()) {
        LoadResult last = load_scene(settings_.last_scene);
        if (last && last.scene->size() > 0) {
            spec_ = settings_.last_scene;
            return std::make_unique<Scene>(std::move(*last.scene));
        }
        restore_error_ = "last scene " + settings_.last_scene + " not loaded (" +
                         (last ? std::string("no triangles") : last.error) +
                         "), showing the default";
    }
    auto loaded = load_scene_or_report(spec_);
    if (!loaded) return nullptr;
    return std::make_unique<Scene>(std::move(*loaded));
}

int Explorer::create_context() {
    GlContextOptions ctx;
    ctx.width = o_.width;
    ctx.height = o_.height;
    ctx.title = "accelscope - " + scene_display_name(spec_);
    ctx.vsync = o_.frames == 0;  // a run with a frame count is a measurement or a screenshot
    std::string error;
    if (o_.headless)
        gpu_.headless = HeadlessContext::create(ctx, error);
    else
        gpu_.window = WindowContext::create(ctx, error);
    if (!gpu_.window && !gpu_.headless) {
        std::cerr << "accelscope view: " << error << "\n";
        return kExitFailure;
    }
    gpu_.debug = std::make_unique<GlDebugCounter>();
    if (o_.headless) {
        gpu_.target = std::make_unique<OffscreenTarget>();
        if (error = gpu_.target->resize(o_.width, o_.height); !error.empty()) {
            std::cerr << "accelscope view: " << error << "\n";
            return kExitFailure;
        }
    }
    gpu_.view_target = std::make_unique<OffscreenTarget>();
    gpu_.view = std::make_unique<SceneView>();
    if (error = gpu_.view->init(); !error.empty()) {
        std::cerr << "accelscope view: " << error << "\n";
        return kExitFailure;
    }
    gpu_.imgui = std::make_unique<ImguiLayer>(gpu_.window ? gpu_.window->window() : nullptr);
    if (!ini_path_.empty()) ImGui::GetIO().IniFilename = ini_path_.c_str();
    if (gpu_.window) {
        glfwSetDropCallback(gpu_.window->window(), on_drop);
        KeyLatch::install(gpu_.window->window());  // after ImGui's callbacks
    }
    return kExitOk;
}

void Explorer::init_state(const Scene& scene) {
    ExplorerState& s = state_;
    s.scene.name = scene_display_name(spec_);
    s.scene.spec = spec_;
    s.scene.triangles = scene.size();
    s.scene.extensions = supported_extensions();
    for (const ProceduralInfo& p : procedural_scenes())
        s.scene.procedural_specs.push_back(std::string("procedural:") + p.name);
    ExplorerSettings recent;
    recent.recent = settings_.recent;
    recent.add_recent(remembered_spec(spec_));
    s.scene.recent = recent.recent;
    for (const PanelInfo& p : panel_infos())
        if (const auto it = settings_.panels.find(p.title); it != settings_.panels.end())
            s.layout.set_open(p.id, it->second);
    const ExplorerSettings::Layout& l = settings_.layout;
    if (l.left) s.layout.left = *l.left;
    if (l.right) s.layout.right = *l.right;
    if (l.bottom) s.layout.bottom = *l.bottom;
    if (l.left_folded) s.layout.left_folded = *l.left_folded;
    if (l.right_folded) s.layout.right_folded = *l.right_folded;
    s.layout.bottom_folded = l.bottom_folded;
    s.layout.hidden = o_.hide_panels;
    s.lesson.file = o_.lesson;
    s.lesson.title = o_.lesson_title;
    s.lesson.notes = o_.notes;
    if (!o_.lesson.empty()) s.lesson.path_input = o_.lesson;
    s.view.raytrace_isa = forced_isa();  // `view --isa`: the View panel shows what was forced
    s.view.raytrace_traversal = o_.tracer;
    s.view.raytrace_difference = o_.difference;
    s.view.time_tracers = o_.time_tracers;
    if (!restore_error_.empty()) s.log.error(restore_error_);
    s.log.info("loaded " + s.scene.name + ", " + std::to_string(scene.size()) + " triangles");
    s.build.next.bvh = o_.params;
    if (o_.structure) {
        s.build.next.kind = o_.structure->kind;
        s.build.next.kd = o_.structure->kd;
        s.build.next.grid = o_.structure->grid;
    }
    s.view.boxes = o_.boxes;
    s.view.view = o_.view;
    if (settings_.box_color) s.view.boxes.color = *settings_.box_color;
    if (settings_.background) s.view.view.background = *settings_.background;
}

// The structures asked for up front are built before the first frame (a headless run's
// screenshot shows them); later builds run on the controller's background job.
void Explorer::build_first_structures() {
    BuildController& builds = session_->builds();
    if (o_.structure && o_.structure->kind != StructureKind::Bvh) {
        builds.build_now(state_, *o_.structure);
    } else if (o_.builds.empty()) {
        AccelBuildParams p;
        p.bvh = o_.params;
        builds.build_now(state_, p);
    }
    for (const BvhBuildParams& b : o_.builds) {
        AccelBuildParams p;
        p.bvh = b;
        builds.build_now(state_, p);
    }
    state_.structures.set_active(0);
}

void Explorer::apply_start_options() {
    ExplorerState& s = state_;
    if (o_.hybrid.rays > 0.0) {
        s.layout.set_open(PanelId::Hybrid, true);
        s.hybrid.rays = o_.hybrid.rays;
        s.hybrid.verify = o_.hybrid.verify;
        s.commands.push(CommandKind::HybridDecide);
    }
    if (o_.cost_lab.open) {
        s.layout.set_open(PanelId::CostLab, true);
        for (PanelId p : {PanelId::Statistics, PanelId::NodeInspector, PanelId::Tree})
            s.layout.set_open(p, false);
        s.cost_lab.rays = *parse_ray_distribution(o_.cost_lab.rays);
        for (size_t i = 0; i < o_.cost_lab.sweep.size() && i < 2; ++i) {
            const SweepParam& p = o_.cost_lab.sweep[i];
            s.cost_lab.axis[i] = {p.name, p.lo, p.hi, int(p.steps), p.log};
        }
        if (o_.cost_lab.sweep.size() == 1) s.cost_lab.axis[1].name.clear();
        s.cost_lab.across_kinds = !o_.cost_lab.kinds.empty();
        s.cost_lab.kinds = o_.cost_lab.kinds;
        s.cost_lab.gpu_time = o_.cost_lab.gpu;
        s.cost_lab.rank_by = o_.cost_lab.rank_gpu ? SweepClock::Gpu : SweepClock::Cpu;
        s.cost_lab.nodes_open = o_.cost_lab.nodes;
        if (!o_.cost_lab.sweep.empty()) s.commands.push(CommandKind::CostLabSweep);
        if (!o_.cost_lab.export_base.empty()) {
            s.cost_lab.export_base = o_.cost_lab.export_base;
            s.commands.push(CommandKind::CostLabExport);  // after the sweep (headless waits)
        }
    }
    stepper_pending_ = o_.stepper.enabled;  // picked once the first frame has the structure
    replay_pending_ = o_.replay.enabled;    // recorded once the first frame has the structure
    if (o_.stepper.enabled || o_.replay.enabled || o_.replay.stream) {
        // Stepping or replaying: its panel takes the right column, above Statistics and Tree.
        for (PanelId p : {PanelId::Statistics, PanelId::NodeInspector}) s.layout.set_open(p, false);
    }
    if (o_.replay.enabled || o_.replay.stream) s.layout.set_open(PanelId::Replay, true);
    s.replay.predict.on = o_.predict;
    if (o_.replay.stream) {
        s.replay.stream.chunks = o_.replay.stream_chunks;
        s.replay.stream.delay_ms = o_.replay.stream_delay_ms;
        s.replay.stream.stop_after = o_.replay.stream_stop_after;
        s.replay.source = RecordingKind::IncrementalBuild;
        s.commands.push(CommandKind::StreamStart);
    }
    if (o_.stepper.enabled) {
        s.layout.set_open(PanelId::Stepper, true);
        s.stepper.traversal = o_.stepper.traversal;
        s.stepper.side_by_side = o_.stepper.compare.has_value();
        if (o_.stepper.compare) s.stepper.traversal_b = *o_.stepper.compare;
        s.stepper.any_hit = o_.stepper.any_hit;
        s.stepper.diagram_angle = o_.stepper.diagram_angle;
        s.stepper.predict.on = o_.predict;
        if (o_.stepper.diagram) s.layout.set_open(PanelId::Diagram, true);
    }
    if (o_.raytrace) {
        s.view.raytrace = true;
        s.view.raytrace_mode = *o_.raytrace;
    }
    for (const auto& [title, open] : o_.panels)  // a lesson's panels, last
        for (const PanelInfo& p : panel_infos())
            if (title == p.title) s.layout.set_open(p.id, open);
    if (o_.left) s.layout.left = *o_.left;
    if (o_.right) s.layout.right = *o_.right;
    if (o_.bottom) s.layout.bottom = *o_.bottom;
}

int Explorer::start() {
    settings_folder_ = o_.no_settings ? std::filesystem::path() : settings_dir();
    if (!settings_folder_.empty()) {
        std::string err;
        settings_ = read_settings(settings_folder_, err);
        if (!err.empty()) std::cerr << "accelscope view: ignoring settings: " << err << "\n";
        // ImGui keeps the floating windows' places here (read at its first frame).
        std::error_code ec;
        std::filesystem::create_directories(settings_folder_, ec);
        if (!ec) ini_path_ = (settings_folder_ / "imgui.ini").string();
    }
    std::unique_ptr<Scene> scene = load_first_scene();
    if (!scene) return kExitFailure;
    if (scene->size() == 0) {
        std::cerr << scene_display_name(spec_) << ": no triangles to show\n";
        return kExitFailure;
    }
    if (const int rc = create_context(); rc != kExitOk) return rc;
    gpu_.view->mesh().upload(*scene);
    gpu_.view->camera().reset(scene->bounds);
    if (o_.camera) gpu_.view->camera().set_camera(*o_.camera);
    init_state(*scene);
    session_ = std::make_unique<Session>(std::move(scene), o_.select_node);
    if (const std::string err = session_->init(); !err.empty()) {
        std::cerr << "accelscope view: " << err << "\n";
        return kExitFailure;
    }
    build_first_structures();
    apply_start_options();
    export_pending_ = !o_.export_steps.outputs.empty();
    return kExitOk;
}

void Explorer::start_exports() {
    StepperState& st = state_.stepper;
    for (Command& c : state_.commands.take(CommandKind::ExportSteps)) {
        StepExportRequest r;
        r.outputs = {c.text};
        r.from = size_t(std::max(st.export_from, 0));
        r.to = size_t(std::max(st.export_to, 0));
        r.of = StepExportRequest::Of(std::clamp(st.export_of, 0, 2));
        if (!export_.active()) export_.start(state_, r);
    }
    // The command line's, once what it exports is there (the stepper's position set, or the
    // replay recorded).
    const bool stepper_ready = st.has_trace() && !stepper_pending_ && !stepper_position_pending_;
    const bool replay_ready =
        !st.has_trace() && !stepper_pending_ && !replay_pending_ && state_.replay.has_recording();
    if (export_pending_ &&
        (stepper_ready || replay_ready || (!o_.stepper.enabled && !o_.replay.enabled))) {
        export_pending_ = false;
        if (!export_.start(state_, o_.export_steps)) export_done_ = true;
    }
}

// File > Quit, F12, Tab, and the stepper's and replay's keys (left / right step back / forward,
// space plays / pauses), taken from the key latch unless a text field has the keyboard.
void Explorer::shortcuts(bool& screenshot) {
    if (state_.commands.take_any(CommandKind::Screenshot)) screenshot = true;
    if (state_.commands.take_any(CommandKind::Quit)) quit_ = true;
    if (!gpu_.window) return;
    const bool keys = !ImGui::GetIO().WantCaptureKeyboard;
    if (!keys) {
        KeyLatch::clear();
        return;
    }
    screenshot |= KeyLatch::take(GLFW_KEY_F12, false) > 0;
    if (KeyLatch::take(GLFW_KEY_TAB, false) % 2 == 1) state_.layout.hidden = !state_.layout.hidden;
    const int right = KeyLatch::take(GLFW_KEY_RIGHT, true);
    const int left = KeyLatch::take(GLFW_KEY_LEFT, true);
    const bool space = KeyLatch::take(GLFW_KEY_SPACE, false) % 2 == 1;
    if (stepper_shown(state_)) {
        for (int i = 0; i < right; ++i) stepper_move(state_.stepper, StepperMove::Forward);
        for (int i = 0; i < left; ++i) stepper_move(state_.stepper, StepperMove::Back);
        if (space) state_.stepper.playing = !state_.stepper.playing;
    } else if (replay_shown(state_)) {
        for (int i = 0; i < right; ++i) replay_move(state_.replay, ReplayMove::Forward);
        for (int i = 0; i < left; ++i) replay_move(state_.replay, ReplayMove::Back);
        if (space) state_.replay.playing = !state_.replay.playing;
    }
}

// A dropped file or a browser / recent choice starts a background load; a finished load
// replaces the session (what refers to the old scene goes first) or logs its error.
void Explorer::take_scene_load() {
    if (!g_dropped.empty()) {
        state_.commands.push(CommandKind::OpenScene, 0, g_dropped.back());
        g_dropped.clear();
    }
    for (Command& c : state_.commands.take(CommandKind::OpenScene)) {
        loader_.start(c.text);
        state_.scene.loading_spec = c.text;
    }
    state_.scene.loading = loader_.running();
    std::optional<LoadResult> loaded = loader_.take();
    if (!loaded) return;
    state_.scene.loading = false;
    std::unique_ptr<Scene> next = apply_load(state_, loader_.spec(), std::move(*loaded));
    if (!next || !install_scene(std::move(next))) return;
    ExplorerSettings add;
    add.recent = state_.scene.recent;
    add.add_recent(remembered_spec(state_.scene.spec));
    state_.scene.recent = add.recent;
    state_.build.next.kind = StructureKind::Bvh;
    state_.build.next.bvh.builder = BvhBuilder::BinnedSah;
    state_.commands.push(CommandKind::Build);
    if (gpu_.window)
        glfwSetWindowTitle(gpu_.window->window(), ("accelscope - " + state_.scene.name).c_str());
}

bool Explorer::install_scene(std::unique_ptr<Scene> next) {
    session_.reset();
    state_.hybrid = HybridPanelState{};  // its decision was for the old scene
    state_.stepper = StepperState{};     // its ray and recordings belong to the old scene
    state_.replay = ReplayState{};       // its recording too
    gpu_.view->mesh().upload(*next);
    gpu_.view->camera().reset(next->bounds);
    session_ = std::make_unique<Session>(std::move(next), kInvalidId);
    if (const std::string err = session_->init(); !err.empty()) {
        std::cerr << "accelscope view: " << err << "\n";
        quit_ = true;
        return false;
    }
    return true;
}

void Explorer::take_lesson_commands() {
    for (Command& c : state_.commands.take(CommandKind::SaveLesson)) {
        if (const std::string err = write_lesson(c.text, capture_lesson()); !err.empty()) {
            state_.log.error("Save lesson: " + err);
        } else {
            state_.lesson.file = c.text;
            state_.log.info("saved the lesson to " + c.text);
        }
    }
    for (Command& c : state_.commands.take(CommandKind::OpenLesson)) open_lesson(c.text);
}

// The lesson's scene is loaded here (the frame waits: a lesson is opened once, before a class),
// then the session starts over with its options; a lesson that cannot be read or whose scene
// does not load leaves everything as it was and says why.
void Explorer::open_lesson(const std::string& file) {
    std::string err;
    std::optional<Lesson> lesson = read_lesson(file, err);
    ExplorerOptions next = o_;
    next.headless = o_.headless;
    if (lesson) err = lesson_to_options(*lesson, file, next);
    LoadResult loaded;
    if (err.empty()) {
        loaded = load_scene(next.scene);
        if (!loaded)
            err = file + ": scene: " + loaded.error;
        else if (loaded.scene->size() == 0)
            err = file + ": scene: " + scene_display_name(next.scene) + " has no triangles";
    }
    if (!err.empty()) {
        state_.log.error("Open lesson: " + err);
        return;
    }
    std::unique_ptr<Scene> scene = apply_load(state_, next.scene, std::move(loaded));
    o_ = std::move(next);
    spec_ = o_.scene;
    init_state(*scene);
    if (!install_scene(std::move(scene))) return;
    if (o_.camera) gpu_.view->camera().set_camera(*o_.camera);
    build_first_structures();
    apply_start_options();
    state_.log.info("opened the lesson " + file);
}

Lesson Explorer::capture_lesson() const {
    const ExplorerState& s = state_;
    Lesson l;
    l.title = s.lesson.title;
    l.scene = s.scene.spec;
    if (const BuiltStructure* a = s.structures.active()) l.structure = a->params;
    l.camera = gpu_.view->camera().camera();
    l.width = o_.width;
    l.height = o_.height;
    const StepperState& st = s.stepper;
    if (st.has_trace()) {
        Lesson::Stepper p;
        p.source = st.source == StepperRaySource::Pixel       ? "pixel"
                   : st.source == StepperRaySource::Secondary ? "secondary"
                                                              : "typed";
        p.pixel_x = st.pixel_x;
        p.pixel_y = st.pixel_y;
        p.ray = st.ray;
        p.traversal = st.traversal;
        if (st.side_by_side) p.compare = st.traversal_b;
        p.any_hit = st.any_hit;
        p.position = st.position;
        l.stepper = p;
    }
    if (s.replay.rec) l.replay = Lesson::Replay{s.replay.rec->kind, s.replay.position};
    if (s.view.raytrace) l.raytrace = s.view.raytrace_mode;
    l.tracer = s.view.raytrace_traversal;
    for (const PanelInfo& p : panel_infos()) l.panels.emplace_back(p.title, s.layout.is_open(p.id));
    l.hide_panels = s.layout.hidden;
    l.left = s.layout.left;
    l.right = s.layout.right;
    l.bottom = s.layout.bottom;
    l.notes = s.lesson.notes;
    return l;
}

// The start options that need the first structure (and the first frame's view size).
void Explorer::start_options_after_build() {
    const uint32_t w = view_rect_.width, h = view_rect_.height;
    if (stepper_pending_ && !state_.active.accel.empty() && o_.stepper.ray) {
        // A lesson's ray, exactly as saved.
        stepper_pending_ = false;
        StepperState& st = state_.stepper;
        st.typed_origin = o_.stepper.ray->origin;
        st.typed_dir = o_.stepper.ray->dir;
        st.typed_tmin = o_.stepper.ray->tmin;
        st.typed_tmax = o_.stepper.ray->tmax;
        state_.commands.push(CommandKind::StepperTypedRay);
        stepper_position_pending_ = true;
    }
    if (stepper_pending_ && !state_.active.accel.empty()) {
        stepper_pending_ = false;
        // A window pixel, as a screenshot shows it; it must fall in the 3D view.
        const ViewRect& v = view_rect_;
        if (!v.contains(float(o_.stepper.x), float(o_.stepper.y))) {
            state_.log.error("--stepper-pixel: " + std::to_string(o_.stepper.x) + "," +
                             std::to_string(o_.stepper.y) + " lies outside the 3D view (x " +
                             std::to_string(v.x) + ".." + std::to_string(v.x + w - 1) + ", y " +
                             std::to_string(v.y) + ".." + std::to_string(v.y + h - 1) + ")");
        } else {
            session_->stepper().pick_pixel(state_, *gpu_.view, o_.stepper.x - v.x,
                                           o_.stepper.y - v.y, w, h);
            gpu_.view->camera().orbit_radians(glm::radians(o_.stepper.orbit_degrees), 0.0f);
            stepper_position_pending_ = true;
        }
    }
    if (replay_pending_ &&
        (state_.structures.active() || o_.replay.source == RecordingKind::IncrementalBuild)) {
        replay_pending_ = false;
        state_.replay.source = o_.replay.source;
        session_->replay().record(state_, true);  // the start position needs the recording
        state_.replay.position = std::min(o_.replay.position, state_.replay.end_position());
    }
}

// The 3D view into its own target at the rectangle's size, then into the window.
void Explorer::draw_view(const ViewRect& r) {
    Session& ses = *session_;
    const uint32_t w = std::max(r.width, 1u), h = std::max(r.height, 1u);
    if (gpu_.view_target->width() != w || gpu_.view_target->height() != h)
        if (const std::string err = gpu_.view_target->resize(w, h); !err.empty())
            std::cerr << "accelscope view: " << err << "\n";
    gpu_.view_target->bind();
    ses.inspection().draw(state_, *gpu_.view, w, h);
    ses.stepper().draw(state_, *gpu_.view, w, h);
    ses.replay().draw(state_, *gpu_.view, w, h);
}

bool Explorer::frame(uint32_t index) {
    const Clock::time_point t0 = Clock::now();
    uint32_t win_w = o_.width, win_h = o_.height;
    unsigned window_fbo = 0;
    if (gpu_.window) {
        KeyLatch::before_poll();  // the key releases held back from the last poll
        gpu_.window->poll_events();
        if (gpu_.window->should_close()) return false;
        gpu_.window->framebuffer_size(win_w, win_h);
    } else {
        window_fbo = gpu_.target->fbo();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, window_fbo);
    gpu_.imgui->begin_frame(win_w, win_h, std::chrono::duration<float>(t0 - last_).count());
    last_ = t0;

    // Panels: they edit their slices and push commands; the view's rectangle is what is left.
    view_rect_ = draw_explorer_panels(state_);
    // A finished scene load or an opened lesson replaces the session: before anything below
    // takes a reference to it.
    take_scene_load();
    take_lesson_commands();
    if (!session_) return false;
    const uint32_t w = view_rect_.width, h = view_rect_.height;
    Session& ses = *session_;
    SceneView& view = *gpu_.view;
    if (gpu_.window) {
        handle_camera_input(view.camera(), view_rect_, state_.view.fly_camera);
        uint32_t x, y;
        if (view_clicked(view_rect_, x, y)) {
            if (ses.inspection().mismatch_at(state_, x, y, w, h)) {
                // A mismatch of the difference view: its ray in the stepper.
                state_.layout.set_open(PanelId::Stepper, true);
                ses.stepper().pick_pixel(state_, view, x, y, w, h);
            } else if (!ses.stepper().handle_click(state_, view, x, y, w, h)) {
                ses.inspection().pick(state_, view, x, y, w, h);
            }
        }
    }
    bool screenshot = false;
    shortcuts(screenshot);
    if (quit_ && gpu_.window) glfwSetWindowShouldClose(gpu_.window->window(), 1);

    if (o_.measure_rebuild && index == 1) {
        state_.build.auto_rebuild = true;
        state_.build.next.bvh.cost.kt *= 1.5f;
        rebuild_kt_ = state_.build.next.bvh.cost.kt;
        rebuild_t0_ = Clock::now();
    }
    // Act on what the panels asked for, before drawing, so this frame shows it.
    ses.builds().update(state_);
    const BuiltStructure* active = state_.structures.active();
    const bool rebuilt_shown = rebuild_t0_ && rebuild_seconds_ < 0.0 && active &&
                               active->params.bvh.cost.kt == rebuild_kt_;
    if (state_.commands.take_any(CommandKind::ResetCamera)) view.camera().reset(ses.scene().bounds);
    // Measurement aid: ACCELSCOPE_BENCH_ORBIT orbits the camera every frame, so a headless run
    // times frames whose mesh pass cannot come from the cache (a moving camera).
    static const bool bench_orbit = std::getenv("ACCELSCOPE_BENCH_ORBIT") != nullptr;
    if (bench_orbit) view.camera().orbit(2.0f, 0.0f);
    const float aspect = h ? float(w) / float(h) : 1.0f;
    if (state_.commands.take_any(CommandKind::FrameAll))
        view.camera().frame(ses.scene().bounds, aspect);
    if (state_.commands.take_any(CommandKind::FrameSelection) &&
        has_selection(state_.active, state_.selection))
        view.camera().frame(state_.active.nodes->box(state_.selection.node), aspect);

    // Headless frames wait for the ray-traced image (and background work), so a screenshot
    // shows it.
    const bool wait = o_.headless;
    ses.inspection().update(state_, view, w, h, wait);
    view.boxes().select(state_.view.boxes);
    state_.view_status.boxes_drawn = view.boxes().instance_count();
    state_.view_status.box_range = view.boxes().value_range();
    start_options_after_build();
    const double dt = ImGui::GetIO().DeltaTime;
    state_.stepper.diagram_up = view.camera().camera().up;  // the diagram's plane holds it
    start_exports();
    export_.before_update(state_);
    ses.stepper().update(state_, dt, wait);
    // The start position, once the recording exists (a kd-tree / grid may be built first).
    if (stepper_position_pending_ && state_.stepper.has_trace()) {
        stepper_position_pending_ = false;
        if (o_.stepper.ray) {  // a lesson's: what the ray was made from
            StepperState& st = state_.stepper;
            st.source = o_.stepper.ray_source == "pixel"       ? StepperRaySource::Pixel
                        : o_.stepper.ray_source == "secondary" ? StepperRaySource::Secondary
                                                               : StepperRaySource::Typed;
            st.pixel_x = o_.stepper.pixel_x;
            st.pixel_y = o_.stepper.pixel_y;
        }
        // Predicting starts at the first decision unless a position was given.
        const size_t start =
            o_.predict && o_.stepper.position == ~size_t(0) ? 0 : o_.stepper.position;
        state_.stepper.position = std::min(start, state_.stepper.end_position());
    }
    ses.replay().update(state_, view, w, h, dt, wait);
    ses.hybrid().update(state_.hybrid, state_.commands, wait);
    // The cost lab works only while its panel is open (a measurement per new structure); its
    // newest measurement of the active structure colours the boxes by EPO term or visits.
    if (state_.layout.is_open(PanelId::CostLab))
        ses.cost_lab().update(state_.cost_lab, state_.structures.active(), state_.build.next,
                              view.camera().camera(), state_.commands, state_.log, wait);
    apply_cost_lab_measures(view);
    state_.commands = Commands{};  // what no controller took (a stale request) is dropped

    // The window: the background where no panel is, the 3D view in its rectangle, the UI.
    const glm::vec3& bg = state_.view.view.background;
    glBindFramebuffer(GL_FRAMEBUFFER, window_fbo);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (w > 0 && h > 0) {
        draw_view(view_rect_);
        gpu_.view_target->blit_to(window_fbo, view_rect_.x, view_rect_.y, win_h);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, window_fbo);
    gpu_.imgui->end_frame();
    glFinish();  // the frame is complete when the GL has executed it
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (rebuilt_shown)
        rebuild_seconds_ = std::chrono::duration<double>(Clock::now() - *rebuild_t0_).count();
    // Headless --time-tracers (without --frames): until every tracer is in the table and the
    // panels have shown it (a frame draws the panels of the state before its update).
    if (index > 0 && state_.view_status.tracers_to_time == 0 && !state_.view.time_tracers)
        ++frames_after_timing_;
    const bool timing_done =
        o_.time_tracers && o_.headless && o_.frames == 0 && frames_after_timing_ >= 2;
    const bool final_frame = (frames_ != 0 && index + 1 == frames_) || timing_done;
    if (export_.after_frame(state_, view_rect_, win_w, win_h) && !o_.export_steps.outputs.empty())
        export_done_ = true;
    if (final_frame && !o_.screenshot.empty())
        write_failed_ |= !save_screenshot(o_.screenshot, win_w, win_h);
    if (screenshot)
        write_failed_ |= !save_screenshot(
            "accelscope-screenshot-" + std::to_string(++screenshots_) + ".png", win_w, win_h);
    if (gpu_.window) gpu_.window->swap_buffers();
    state_.view_status.frame_ms = ms;
    times_.add(ms);
    if (o_.measure_rebuild && rebuild_seconds_ >= 0.0) return false;
    if (timing_done) return false;
    if (export_done_) return false;  // `view --export`: done
    return !quit_ || !gpu_.window;
}

void Explorer::apply_cost_lab_measures(SceneView& view) {
    const BuiltStructure* active = state_.structures.active();
    const std::vector<CostLabEntry>& h = state_.cost_lab.history;
    // Again after the overlay took new nodes of the same structure (they clear the measures).
    const bool cleared = !h.empty() && !h.back().node_visits.empty() &&
                         !view.boxes().has_measured(BoxColorMode::Visits);
    if (active && !h.empty() && h.back().serial == active->serial &&
        (h.back().id != measures_shown_ || cleared)) {
        view.boxes().set_measured(h.back().node_epo, h.back().node_visits);
        measures_shown_ = h.back().id;
    }
    // A gpu-sah tree's build phases, again after the overlay took new nodes.
    if (active && active->gpu_pool && !view.boxes().has_measured(BoxColorMode::BuildPhase))
        view.boxes().set_build_phase(active->gpu_pool->node_phase);
    ViewStatus& st = state_.view_status;
    st.phase_known = view.boxes().has_measured(BoxColorMode::BuildPhase);
    st.epo_measured = view.boxes().has_measured(BoxColorMode::EpoShare);
    st.visits_measured = view.boxes().has_measured(BoxColorMode::Visits);
    // The Boxes panel's histogram, again when the boxes or their colouring changed.
    const BoxSelection& sel = state_.view.boxes;
    if (view.boxes().generation() != histogram_generation_ || sel.mode != histogram_mode_) {
        histogram_generation_ = view.boxes().generation();
        histogram_mode_ = sel.mode;
        st.box_histogram = sel.color_by_depth && sel.mode != BoxColorMode::Depth
                               ? view.boxes().value_histogram(sel.mode, 32, st.box_histogram_range)
                               : std::vector<float>{};
    }
}

void Explorer::report() const {
    const ExplorerState& s = state_;
    const Scene& scene = session_->scene();
    if (const BuiltStructure* a = s.structures.active()) {
        const StructureKindRow& k = kind_row(a->kind());
        if (a->kind() == StructureKind::Bvh)
            std::printf(
                "view       %s (%zu triangles), %s BVH of %llu nodes, depth %u, built in "
                "%.3f s\n",
                s.scene.name.c_str(), scene.size(), builder_name(a->params.bvh.builder),
                static_cast<unsigned long long>(a->summary.nodes), a->summary.depth_max,
                a->seconds);
        else
            std::printf("view       %s (%zu triangles), %s of %llu %s, depth %u, built in %.3f s\n",
                        s.scene.name.c_str(), scene.size(), structure_title(a->params).c_str(),
                        static_cast<unsigned long long>(a->summary.nodes), k.node_word,
                        a->summary.depth_max, a->seconds);
    } else {
        std::printf("view       %s (%zu triangles), no structure\n", s.scene.name.c_str(),
                    scene.size());
    }
    std::printf("structures %zu, active %s\n", s.structures.size(),
                s.structures.active() ? s.structures.active()->name.c_str() : "none");
    std::printf("context    %s, %s\n", o_.headless ? "headless EGL" : "GLFW window",
                current_gl_version().c_str());
    std::printf("boxes      %llu drawn (depth %u..%u%s)\n",
                static_cast<unsigned long long>(s.view_status.boxes_drawn), s.view.boxes.depth_min,
                s.view.boxes.depth_max, s.view.boxes.leaves_only ? ", leaves only" : "");
    std::printf("layout     3D view %u x %u at (%u, %u) of %u x %u (%.1f%%)%s\n", view_rect_.width,
                view_rect_.height, view_rect_.x, view_rect_.y, o_.width, o_.height,
                100.0 * double(view_rect_.width) * view_rect_.height /
                    std::max(1.0, double(o_.width) * o_.height),
                s.layout.hidden ? ", panels hidden" : "");
    std::printf("frames     %u at %u x %u, first %.2f ms\n", times_.drawn, o_.width, o_.height,
                times_.first);
    if (times_.timed)
        std::printf("frame time %.2f ms mean, %.2f min, %.2f max (frames 2..%u)\n",
                    times_.sum / times_.timed, times_.min, times_.max, times_.drawn);
    if (o_.measure_rebuild)
        std::printf(
            "rebuild    K_T change to the rebuilt structure on screen: %s (auto-rebuild waits "
            "%.0f ms for the value to settle)\n",
            rebuild_seconds_ >= 0.0 ? (std::to_string(rebuild_seconds_) + " s").c_str()
                                    : "not seen",
            std::chrono::duration<double, std::milli>(BuildController::kAutoRebuildDelay).count());
    session_->inspection().report(s);
    session_->stepper().report(s);
    if (!export_.summary().empty()) std::printf("export     %s\n", export_.summary().c_str());
    session_->replay().report(s);
    session_->hybrid().report(s.hybrid);
    if (s.layout.is_open(PanelId::CostLab)) session_->cost_lab().report(s.cost_lab);
    // The errors the Messages panel showed (a headless run has no panel).
    for (const MessageLog::Entry& m : s.log.entries())
        if (m.level == MessageLog::Level::Error) std::printf("error      %s\n", m.text.c_str());
    std::printf("gl errors  %llu\n", static_cast<unsigned long long>(gpu_.debug->errors()));
    for (const std::string& m : gpu_.debug->messages())
        std::fprintf(stderr, "gl error: %s\n", m.c_str());
}

void Explorer::save_settings() {
    if (settings_folder_.empty()) return;
    ExplorerSettings& st = settings_;
    st.recent = state_.scene.recent;
    st.last_scene = remembered_spec(state_.scene.spec);
    for (const PanelInfo& p : panel_infos()) st.panels[p.title] = state_.layout.is_open(p.id);
    const LayoutState& l = state_.layout;
    st.layout = {l.left, l.right, l.bottom, l.left_folded, l.right_folded, l.bottom_folded};
    st.box_color = state_.view.boxes.color;
    st.background = state_.view.view.background;
    if (const std::string err = write_settings(settings_folder_, st); !err.empty())
        std::cerr << "accelscope view: settings not saved: " << err << "\n";
    else
        std::printf("settings   %s\n", (settings_folder_ / "settings.json").string().c_str());
}

int Explorer::run() {
    if (const int rc = start(); rc != kExitOk) return rc;
    // --measure-rebuild without --frames in a headless run: until the rebuilt structure is shown
    // (the loop ends there), at most kMeasureRebuildFrames.
    const uint32_t headless_frames =
        o_.measure_rebuild || o_.time_tracers || !o_.export_steps.outputs.empty()
            ? ExplorerOptions::kMeasureRebuildFrames
            : ExplorerOptions::kHeadlessFrames;
    frames_ = o_.frames ? o_.frames : (o_.headless ? headless_frames : 0);
    for (uint32_t i = 0; frames_ == 0 || i < frames_; ++i)
        if (o_.stop.stop_requested() || !frame(i)) break;
    if (!session_) return kExitFailure;
    if (!o_.stepper.diagram_svg.empty()) {
        const RayDiagram& d = state_.stepper.diagram;
        std::ofstream out(o_.stepper.diagram_svg);
        out << ray_diagram_svg(d, 900, 480, "accelscope ray diagram");
        if (!out) {
            std::cerr << "--diagram-svg: " << o_.stepper.diagram_svg << ": cannot be written\n";
            write_failed_ = true;
        } else {
            std::printf("diagram    %zu sections, %zu shapes, written to %s\n", d.sections,
                        d.shapes.size(), o_.stepper.diagram_svg.c_str());
        }
    }
    if (!o_.save_lesson.empty()) {
        if (const std::string err = write_lesson(o_.save_lesson, capture_lesson()); !err.empty()) {
            std::cerr << "--save-lesson: " << err << "\n";
            write_failed_ = true;
        } else {
            std::printf("lesson     written to %s\n", o_.save_lesson.c_str());
        }
    }
    report();
    save_settings();
    if (export_.failed() || (!o_.export_steps.outputs.empty() && export_.summary().empty()))
        return kExitFailure;
    return write_failed_ ? kExitFailure : kExitOk;
}

}  // namespace

int run_explorer(const ExplorerOptions& options) { return Explorer(options).run(); }

}  // namespace accelscope
