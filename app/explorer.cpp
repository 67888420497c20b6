#include "app/explorer.h"

#include "app/active_overlay.h"
#include "app/cli_common.h"
#include "app/explorer_hybrid.h"
#include "app/explorer_inspection.h"
#include "app/explorer_replay.h"
#include "app/explorer_settings.h"
#include "app/explorer_stepper.h"
#include "app/key_latch.h"
#include "app/scene_loader.h"
#include "app/write_png.h"
#include "assets/load_scene.h"
#include "assets/procedural.h"
#include "core/bvh/stats/bvh_stats.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/gl_debug.h"
#include "render/offscreen_target.h"
#include "render/readback.h"
#include "ui/active_structure.h"
#include "ui/build_controller.h"
#include "ui/imgui_include.h"
#include "ui/imgui_layer.h"
#include "ui/panels.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string_view>

namespace accelscope {

namespace {

using Clock = std::chrono::steady_clock;

// Everything with GL objects lives here, declared after the context so it is destroyed first.
struct Gpu {
    std::unique_ptr<WindowContext> window;
    std::unique_ptr<HeadlessContext> headless;
    std::unique_ptr<GlDebugCounter> debug;
    std::unique_ptr<OffscreenTarget> target;  // headless only
    std::unique_ptr<SceneView> view;
    std::unique_ptr<ImguiLayer> imgui;
    std::unique_ptr<ExplorerInspection> inspection;
    std::unique_ptr<ExplorerStepper> stepper;
    std::unique_ptr<ExplorerReplay> replay;

    ~Gpu() {
        // Reverse order of creation; the context goes last.
        replay.reset();
        stepper.reset();
        inspection.reset();
        imgui.reset();
        view.reset();
        target.reset();
        debug.reset();
    }
};

// Interactive camera: mouse input that ImGui does not claim (it is not over a panel).
// Fly mode: WASD moves, Q/E go down/up, right drag looks around; the wheel still zooms.
void handle_camera_input(SceneView& view, uint32_t height, bool fly) {
    const ImGuiIO& io = ImGui::GetIO();
    OrbitCamera& cam = view.camera();
    if (fly && !io.WantCaptureKeyboard) {
        const auto key = [](int k) { return ImGui::IsKeyDown(k) ? 1.0f : 0.0f; };
        const glm::vec3 move(key(GLFW_KEY_D) - key(GLFW_KEY_A), key(GLFW_KEY_E) - key(GLFW_KEY_Q),
                             key(GLFW_KEY_W) - key(GLFW_KEY_S));
        if (move != glm::vec3(0.0f)) cam.fly(move, io.DeltaTime);
    }
    if (io.WantCaptureMouse) return;
    if (fly) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Right)) cam.look(io.MouseDelta.x, io.MouseDelta.y);
        if (io.MouseWheel != 0.0f) cam.zoom(io.MouseWheel);
        return;
    }
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) cam.orbit(io.MouseDelta.x, io.MouseDelta.y);
    if (ImGui::IsMouseDown(ImGuiMouseButton_Right))
        cam.pan(io.MouseDelta.x, io.MouseDelta.y, float(height));
    if (io.MouseWheel != 0.0f) cam.zoom(io.MouseWheel);
}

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

}  // namespace

int run_explorer(const ExplorerOptions& o) {
    // Settings: with no SCENE, the last scene shown, when it still loads (else the default).
    const std::filesystem::path settings_folder =
        o.no_settings ? std::filesystem::path() : settings_dir();
    ExplorerSettings settings;
    if (!settings_folder.empty()) {
        std::string err;
        settings = read_settings(settings_folder, err);
        if (!err.empty()) std::cerr << "accelscope view: ignoring settings: " << err << "\n";
    }
    std::string spec = o.scene;
    std::unique_ptr<Scene> scene;
    std::string restore_error;
    if (spec.empty() && !settings.last_scene.empty()) {
        LoadResult last = load_scene(settings.last_scene);
        if (last && last.scene->size() > 0) {
            spec = settings.last_scene;
            scene = std::make_unique<Scene>(std::move(*last.scene));
        } else {
            restore_error = "last scene " + settings.last_scene + " not loaded (" +
                            (last ? std::string("no triangles") : last.error) +
                            "), showing the default";
        }
    }
    if (!scene) {
        auto loaded = load_scene_or_report(spec);
        if (!loaded) return kExitFailure;
        scene = std::make_unique<Scene>(std::move(*loaded));
    }
    if (scene->size() == 0) {
        std::cerr << scene_display_name(spec) << ": no triangles to show\n";
        return kExitFailure;
    }
    // ImGui reads the layout from here at its first frame and writes it when its context goes,
    // which is before this string goes (declared before gpu).
    std::string ini_path;
    if (!settings_folder.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(settings_folder, ec);
        if (!ec) ini_path = (settings_folder / "imgui.ini").string();
    }

    Gpu gpu;
    GlContextOptions ctx_options;
    ctx_options.width = o.width;
    ctx_options.height = o.height;
    ctx_options.title = "accelscope - " + scene_display_name(spec);
    // A run with a frame count is a measurement or a screenshot: do not wait for vertical sync.
    ctx_options.vsync = o.frames == 0;
    std::string error;
    if (o.headless)
        gpu.headless = HeadlessContext::create(ctx_options, error);
    else
        gpu.window = WindowContext::create(ctx_options, error);
    if (!gpu.window && !gpu.headless) {
        std::cerr << "accelscope view: " << error << "\n";
        return kExitFailure;
    }
    gpu.debug = std::make_unique<GlDebugCounter>();
    if (o.headless) {
        gpu.target = std::make_unique<OffscreenTarget>();
        if (error = gpu.target->resize(o.width, o.height); !error.empty()) {
            std::cerr << "accelscope view: " << error << "\n";
            return kExitFailure;
        }
    }
    gpu.view = std::make_unique<SceneView>();
    if (error = gpu.view->init(); !error.empty()) {
        std::cerr << "accelscope view: " << error << "\n";
        return kExitFailure;
    }
    SceneView& view = *gpu.view;
    view.mesh().upload(*scene);
    view.camera().reset(scene->bounds);

    ExplorerState state;
    state.scene_name = scene_display_name(spec);
    state.scene_spec = spec;
    state.scene_triangles = scene->size();
    state.scene_extensions = supported_extensions();
    for (const ProceduralInfo& p : procedural_scenes())
        state.procedural_specs.push_back(std::string("procedural:") + p.name);
    state.recent = settings.recent;
    {
        ExplorerSettings add;
        add.recent = state.recent;
        add.add_recent(remembered_spec(spec));
        state.recent = add.recent;
    }
    for (size_t i = 0; i < kPanelCount; ++i)
        if (const auto it = settings.panels.find(panel_names()[i]); it != settings.panels.end())
            state.panel_open[i] = it->second;
    if (!restore_error.empty()) state.log.error(restore_error);
    state.log.info("loaded " + state.scene_name + ", " + std::to_string(scene->size()) +
                   " triangles");
    state.params = o.params;
    if (o.structure) {
        state.kind = o.structure->kind;
        state.kd_params = o.structure->kd;
        state.grid_params = o.structure->grid;
    }
    state.boxes = o.boxes;
    state.view = o.view;
    if (settings.box_color) state.boxes.color = *settings.box_color;
    if (settings.background) state.view.background = *settings.background;
    view.boxes().select(state.boxes);
    // The structures asked for up front are built before the first frame (a headless run's
    // screenshot shows them); later builds run on the controller's background job.
    auto builds = std::make_unique<BuildController>(*scene);
    if (o.structure && o.structure->kind != StructureKind::Bvh)
        builds->build_now(state, *o.structure);
    else if (o.builds.empty())
        builds->build_now(state, o.params);
    for (const BvhBuildParams& p : o.builds) builds->build_now(state, p);
    state.structures.set_active(0);
    builds->update(state);
    SceneLoader loader;
    show_active(state, view, state.tree_depth);

    gpu.imgui = std::make_unique<ImguiLayer>(gpu.window ? gpu.window->window() : nullptr);
    if (!ini_path.empty()) ImGui::GetIO().IniFilename = ini_path.c_str();
    if (gpu.window) {
        glfwSetDropCallback(gpu.window->window(), on_drop);
        KeyLatch::install(gpu.window->window());  // after ImGui's callbacks
    }
    gpu.inspection = std::make_unique<ExplorerInspection>(*scene, o.select_node);
    if (error = gpu.inspection->init(); !error.empty()) {
        std::cerr << "accelscope view: " << error << "\n";
        return kExitFailure;
    }
    gpu.stepper = std::make_unique<ExplorerStepper>(*scene);
    if (error = gpu.stepper->init(); !error.empty()) {
        std::cerr << "accelscope view: " << error << "\n";
        return kExitFailure;
    }
    gpu.replay = std::make_unique<ExplorerReplay>(*scene);
    if (error = gpu.replay->init(); !error.empty()) {
        std::cerr << "accelscope view: " << error << "\n";
        return kExitFailure;
    }
    auto hybrid = std::make_unique<ExplorerHybrid>(*scene);
    if (o.hybrid.rays > 0.0) {
        state.panel_open[kHybridPanel] = true;
        state.hybrid.rays = o.hybrid.rays;
        state.hybrid.verify = o.hybrid.verify;
        state.hybrid.requested = true;
    }
    bool stepper_pending = o.stepper.enabled;  // picked once the first frame has the active tree
    bool stepper_position_pending = false;
    bool replay_pending = o.replay.enabled;  // recorded once the first frame has the active tree
    if (o.stepper.enabled || o.replay.enabled || o.replay.stream) {
        // Stepping or replaying: the panel takes the right column, the 3D view keeps the middle.
        for (const char* name : {"Statistics", "View", "Tree", "Node inspector"})
            for (size_t i = 0; i < kPanelCount; ++i)
                if (std::string_view(panel_names()[i]) == name) state.panel_open[i] = false;
    }
    if (o.replay.enabled || o.replay.stream) state.panel_open[kReplayPanel] = true;
    if (o.replay.stream) {
        state.replay.stream.chunks = o.replay.stream_chunks;
        state.replay.stream.delay_ms = o.replay.stream_delay_ms;
        state.replay.stream.stop_after = o.replay.stream_stop_after;
        state.replay.stream.start_requested = true;
        state.replay.source = RecordingKind::IncrementalBuild;
    }
    if (o.stepper.enabled) {
        state.panel_open[kStepperPanel] = true;
        state.stepper.traversal = o.stepper.traversal;
        state.stepper.side_by_side = o.stepper.compare.has_value();
        if (o.stepper.compare) state.stepper.traversal_b = *o.stepper.compare;
        state.stepper.any_hit = o.stepper.any_hit;
    }
    if (o.raytrace) {
        state.raytrace = true;
        state.raytrace_mode = *o.raytrace;
    }

    // --measure-rebuild without --frames in a headless run: until the rebuilt structure is shown
    // (the loop ends there), at most kMeasureRebuildFrames.
    const uint32_t headless_frames = o.measure_rebuild ? ExplorerOptions::kMeasureRebuildFrames
                                                       : ExplorerOptions::kHeadlessFrames;
    const uint32_t frames = o.frames ? o.frames : (o.headless ? headless_frames : 0);
    double sum_ms = 0.0, min_ms = 1e30, max_ms = 0.0, first_ms = 0.0;
    uint32_t timed = 0, drawn = 0;
    int screenshots = 0;
    bool write_failed = false;
    Clock::time_point last = Clock::now();
    std::optional<Clock::time_point> rebuild_t0;  // --measure-rebuild: when K_T changed
    float rebuild_kt = 0.0f;
    double rebuild_seconds = -1.0;
    for (uint32_t frame = 0; frames == 0 || frame < frames; ++frame) {
        const Clock::time_point t0 = Clock::now();
        uint32_t w = o.width, h = o.height;
        if (gpu.window) {
            KeyLatch::before_poll();  // the key releases held back from the last poll
            gpu.window->poll_events();
            if (gpu.window->should_close()) break;
            gpu.window->framebuffer_size(w, h);
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
        } else {
            gpu.target->bind();
        }
        gpu.imgui->begin_frame(w, h, std::chrono::duration<float>(t0 - last).count());
        last = t0;
        bool f12 = false;
        if (gpu.window) {
            handle_camera_input(view, h, state.fly_camera);
            if (!gpu.stepper->handle_click(state, view, w, h))
                gpu.inspection->handle_click(state, view, w, h);
            // Shortcuts from the key latch (every press, however short), unless a text field
            // has the keyboard.
            const bool keys = !ImGui::GetIO().WantCaptureKeyboard;
            if (!keys) KeyLatch::clear();
            f12 = keys && KeyLatch::take(GLFW_KEY_F12, false) > 0;
            const int right = KeyLatch::take(GLFW_KEY_RIGHT, true);
            const int left = KeyLatch::take(GLFW_KEY_LEFT, true);
            const bool space = KeyLatch::take(GLFW_KEY_SPACE, false) % 2 == 1;
            // Stepper keys: left / right step back / forward, space plays / pauses.
            if (keys && state.panel_open[kStepperPanel] && state.stepper.has_trace()) {
                for (int i = 0; i < right; ++i) stepper_move(state.stepper, StepperMove::Forward);
                for (int i = 0; i < left; ++i) stepper_move(state.stepper, StepperMove::Back);
                if (space) state.stepper.playing = !state.stepper.playing;
            } else if (keys && replay_shown(state)) {
                // The same keys for the optimisation replay (when the stepper does not take them).
                for (int i = 0; i < right; ++i) replay_move(state.replay, ReplayMove::Forward);
                for (int i = 0; i < left; ++i) replay_move(state.replay, ReplayMove::Back);
                if (space) state.replay.playing = !state.replay.playing;
            }
        }
        draw_panels(state);
        if (state.quit_requested && gpu.window) glfwSetWindowShouldClose(gpu.window->window(), 1);
        if (state.screenshot_requested) {
            state.screenshot_requested = false;
            f12 = true;
        }

        // Scenes: a dropped file or a browser / recent choice starts a background load; a finished
        // load replaces the scene (what refers to the old one goes first) or logs its error.
        if (!g_dropped.empty()) {
            state.open_requested = g_dropped.back();
            g_dropped.clear();
        }
        if (!state.open_requested.empty()) {
            loader.start(state.open_requested);
            state.loading_spec = state.open_requested;
            state.open_requested.clear();
        }
        state.loading = loader.running();
        if (std::optional<LoadResult> loaded = loader.take()) {
            state.loading = false;
            if (std::unique_ptr<Scene> next =
                    apply_load(state, loader.spec(), std::move(*loaded))) {
                gpu.replay.reset();
                gpu.stepper.reset();
                gpu.inspection.reset();
                builds.reset();
                hybrid.reset();
                scene = std::move(next);
                hybrid = std::make_unique<ExplorerHybrid>(*scene);
                state.hybrid = HybridPanelState{};  // its decision was for the old scene
                builds = std::make_unique<BuildController>(*scene);
                gpu.inspection = std::make_unique<ExplorerInspection>(*scene, kInvalidId);
                gpu.stepper = std::make_unique<ExplorerStepper>(*scene);
                state.stepper = StepperState{};  // its ray and recordings belong to the old scene
                gpu.replay = std::make_unique<ExplorerReplay>(*scene);
                state.replay = ReplayState{};  // its recording too
                if (error = gpu.inspection->init(); error.empty()) error = gpu.stepper->init();
                if (error.empty()) error = gpu.replay->init();
                if (!error.empty()) {
                    std::cerr << "accelscope view: " << error << "\n";
                    return kExitFailure;
                }
                view.mesh().upload(*scene);
                view.camera().reset(scene->bounds);
                ExplorerSettings add;
                add.recent = state.recent;
                add.add_recent(remembered_spec(state.scene_spec));
                state.recent = add.recent;
                state.params.builder = BvhBuilder::BinnedSah;
                state.build_requested = true;
                show_active(state, view, state.tree_depth);
                if (gpu.window)
                    glfwSetWindowTitle(gpu.window->window(),
                                       ("accelscope - " + state.scene_name).c_str());
            }
        }

        if (o.measure_rebuild && frame == 1) {
            state.auto_rebuild = true;
            state.params.cost.kt *= 1.5f;
            rebuild_kt = state.params.cost.kt;
            rebuild_t0 = Clock::now();
        }
        // Act on what the panels asked for, before drawing, so this frame shows it.
        if (builds->update(state)) show_active(state, view, state.tree_depth);
        const bool rebuilt_shown = rebuild_t0 && rebuild_seconds < 0.0 &&
                                   state.structures.active() &&
                                   state.structures.active()->params.cost.kt == rebuild_kt;
        if (state.reset_camera_requested) {
            state.reset_camera_requested = false;
            view.camera().reset(scene->bounds);
        }
        // Measurement aid: ACCELSCOPE_BENCH_ORBIT set orbits the camera every frame, so a headless
        // run times frames whose mesh pass cannot come from the cache (a moving camera).
        static const bool bench_orbit = std::getenv("ACCELSCOPE_BENCH_ORBIT") != nullptr;
        if (bench_orbit) view.camera().orbit(2.0f, 0.0f);
        if (state.frame_all_requested) {
            state.frame_all_requested = false;
            view.camera().frame(scene->bounds, h ? float(w) / float(h) : 1.0f);
        }
        if (state.frame_selection_requested) {
            state.frame_selection_requested = false;
            if (const std::optional<Aabb> box = selected_box(state))
                view.camera().frame(*box, h ? float(w) / float(h) : 1.0f);
        }
        view.boxes().select(state.boxes);
        state.boxes_drawn = view.boxes().instance_count();
        state.box_range = view.boxes().value_range();

        // Headless frames wait for the ray-traced image, so a screenshot shows it.
        gpu.inspection->update(state, view, w, h, o.headless);
        if (stepper_pending && !state.accel.empty()) {
            stepper_pending = false;
            gpu.stepper->pick_pixel(state, view, o.stepper.x, o.stepper.y, w, h);
            view.camera().orbit_radians(glm::radians(o.stepper.orbit_degrees), 0.0f);
            stepper_position_pending = true;
        }
        gpu.stepper->update(state, ImGui::GetIO().DeltaTime, o.headless);
        // The start position, once the recording exists (a kd-tree / grid may be built first).
        if (stepper_position_pending && state.stepper.has_trace()) {
            stepper_position_pending = false;
            state.stepper.position = std::min(o.stepper.position, state.stepper.end_position());
        }
        if (replay_pending &&
            (state.structures.active() || o.replay.source == RecordingKind::IncrementalBuild)) {
            replay_pending = false;
            state.replay.source = o.replay.source;
            gpu.replay->record(state, true);  // the start position needs the recording
            state.replay.position = std::min(o.replay.position, state.replay.end_position());
        }
        gpu.replay->update(state, view, w, h, ImGui::GetIO().DeltaTime, o.headless);
        hybrid->update(state.hybrid, o.headless);
        gpu.inspection->draw(state, view, w, h);
        gpu.stepper->draw(state, view, w, h);
        gpu.replay->draw(state, view, w, h);
        gpu.imgui->end_frame();
        // The frame is complete when the GL has executed it, not when the calls were queued.
        glFinish();
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (rebuilt_shown)
            rebuild_seconds = std::chrono::duration<double>(Clock::now() - *rebuild_t0).count();

        const bool final_frame = frames != 0 && frame + 1 == frames;
        if (final_frame && !o.screenshot.empty())
            write_failed |= !save_screenshot(o.screenshot, w, h);
        if (f12)
            write_failed |= !save_screenshot(
                "accelscope-screenshot-" + std::to_string(++screenshots) + ".png", w, h);
        if (gpu.window) gpu.window->swap_buffers();

        state.frame_ms = ms;
        if (o.measure_rebuild && rebuild_seconds >= 0.0) {
            ++drawn;
            break;
        }
        ++drawn;
        // The first frame compiles and JITs shaders (llvmpipe): reported apart from the rest.
        if (frame == 0) {
            first_ms = ms;
        } else {
            sum_ms += ms;
            min_ms = std::min(min_ms, ms);
            max_ms = std::max(max_ms, ms);
            ++timed;
        }
    }

    if (const BuiltStructure* a = state.structures.active(); a && a->kind != StructureKind::Bvh)
        std::printf(
            "view       %s (%zu triangles), %s of %llu %s, depth %u, built in %.3f s\n",
            state.scene_name.c_str(), scene->size(), structure_title(a->build_params()).c_str(),
            static_cast<unsigned long long>(a->summary.nodes),
            a->kind == StructureKind::Grid ? "cells" : "nodes", a->summary.depth_max, a->seconds);
    else
        std::printf(
            "view       %s (%zu triangles), %s BVH of %llu nodes, depth %u, built in %.3f s\n",
            state.scene_name.c_str(), scene->size(), builder_name(state.built_params.builder),
            static_cast<unsigned long long>(state.stats.nodes), state.stats.depth_max,
            state.build_seconds);
    std::printf("structures %zu, active %s\n", state.structures.size(),
                state.structures.active() ? state.structures.active()->name.c_str() : "none");
    std::printf("context    %s, %s\n", o.headless ? "headless EGL" : "GLFW window",
                current_gl_version().c_str());
    std::printf("boxes      %llu drawn (depth %u..%u%s)\n",
                static_cast<unsigned long long>(state.boxes_drawn), state.boxes.depth_min,
                state.boxes.depth_max, state.boxes.leaves_only ? ", leaves only" : "");
    std::printf("frames     %u at %u x %u, first %.2f ms\n", drawn, o.width, o.height, first_ms);
    if (timed)
        std::printf("frame time %.2f ms mean, %.2f min, %.2f max (frames 2..%u)\n", sum_ms / timed,
                    min_ms, max_ms, drawn);
    if (o.measure_rebuild)
        std::printf(
            "rebuild    K_T change to the rebuilt structure on screen: %s (auto-rebuild waits %.0f "
            "ms for "
            "the value to settle)\n",
            rebuild_seconds >= 0.0 ? (std::to_string(rebuild_seconds) + " s").c_str() : "not seen",
            std::chrono::duration<double, std::milli>(BuildController::kAutoRebuildDelay).count());
    gpu.inspection->report(state);
    gpu.stepper->report(state);
    gpu.replay->report(state);
    hybrid->report(state.hybrid);
    // The errors the Messages panel showed (a headless run has no panel).
    for (const MessageLog::Entry& m : state.log.entries())
        if (m.level == MessageLog::Level::Error) std::printf("error      %s\n", m.text.c_str());
    std::printf("gl errors  %llu\n", static_cast<unsigned long long>(gpu.debug->errors()));
    for (const std::string& m : gpu.debug->messages())
        std::fprintf(stderr, "gl error: %s\n", m.c_str());
    if (!settings_folder.empty()) {
        settings.recent = state.recent;
        settings.last_scene = remembered_spec(state.scene_spec);
        for (size_t i = 0; i < kPanelCount; ++i)
            settings.panels[panel_names()[i]] = state.panel_open[i];
        settings.box_color = state.boxes.color;
        settings.background = state.view.background;
        if (const std::string err = write_settings(settings_folder, settings); !err.empty())
            std::cerr << "accelscope view: settings not saved: " << err << "\n";
        else
            std::printf("settings   %s\n", (settings_folder / "settings.json").string().c_str());
    }
    return write_failed ? kExitFailure : kExitOk;
}

}  // namespace accelscope
