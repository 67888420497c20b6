// `accelscope view [SCENE] [build options] [--structure bvh|kdtree|grid, kd-tree / grid options]
// [--build B1,B2,...] [--frames N --screenshot OUT.png]
//  [--depth-min A --depth-max B] [--leaves-only] [--wireframe] [--select-node N] [--raytrace MODE]
//  [--stepper-pixel X,Y [--stepper-traversal T] [--stepper-compare T] [--stepper-position N|end]
//   [--stepper-any-hit]] [--replay [--replay-position N|end] [--replay-source
//   optimisation|incremental]] [--width W --height H] [--headless] [--no-settings]`:
// (with no SCENE, the last scene of the saved settings, when it still loads)
// the explorer window (or, with --headless, the same frames rendered offscreen through EGL).
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli_common.h"
#include "app/cli/cli_ray_options.h"
#include "app/cli/cli_structure.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/parse_list.h"
#include "app/explorer/embree_tracers.h"
#include "app/explorer/explorer.h"
#include "app/explorer/gpu_view.h"
#include "app/explorer/lesson.h"
#include "core/accel/structure_kinds.h"
#include "ui/hybrid_state.h"
#include "ui/replay_state.h"

namespace accelscope {

namespace {

struct ViewCommandOptions {
    std::string scene;
    BuildOptions build;
    StructureOptions structure;       // --structure kdtree|grid and their parameters
    RayOptions ray;                   // --isa, --camera
    std::vector<std::string> builds;  // --build: builder names, one structure each
    unsigned threads = 0;
    ExplorerOptions explorer;
    std::string raytrace;                     // --raytrace MODE
    std::string tracer;                       // --tracer NAME
    std::vector<std::string> cost_lab_sweep;  // --cost-lab-sweep SPEC...
    std::vector<std::string> cost_lab_kinds;  // --cost-lab-kinds KIND,...
    std::string cost_lab_rank = "cpu";        // --cost-lab-rank cpu|gpu
    std::string color_by;                     // --color-by MODE
    std::string stepper_pixel, stepper_traversal = traversal_name(Traversal::Stackless),
                               stepper_compare;
    std::string stepper_position;  // a number or "end"
    std::string replay_position;   // a number or "end"
    std::string replay_source = "optimisation";
    std::string lesson;  // --lesson FILE
    std::string export_of = "view";
};

// --replay-position into e.replay; prints the problem and returns false when it is bad.
bool resolve_replay_options(const ViewCommandOptions& o, ExplorerOptions& e) {
    if (!e.replay.enabled) return true;
    e.replay.source = o.replay_source == "incremental" ? RecordingKind::IncrementalBuild
                                                       : RecordingKind::Optimisation;
    if (o.replay_position.empty() || o.replay_position == "end") return true;
    const auto n = parse_list<size_t>(o.replay_position, 1);
    if (!n) {
        std::cerr << "--replay-position: '" << o.replay_position
                  << "' is neither a non-negative integer nor 'end'\n";
        return false;
    }
    e.replay.position = (*n)[0];
    return true;
}

// The --stepper-* options into e.stepper; prints the problem and returns false when one is bad.
bool resolve_stepper_options(const ViewCommandOptions& o, ExplorerOptions& e) {
    if (o.stepper_pixel.empty()) return true;
    const auto xy = parse_list<uint32_t>(o.stepper_pixel, 2);
    if (!xy) {
        std::cerr << "--stepper-pixel: '" << o.stepper_pixel
                  << "' is not X,Y (two non-negative integers)\n";
        return false;
    }
    if ((*xy)[0] >= e.width || (*xy)[1] >= e.height) {
        std::cerr << "--stepper-pixel: " << (*xy)[0] << "," << (*xy)[1] << " lies outside the "
                  << e.width << " x " << e.height << " view (x in 0.." << e.width - 1
                  << ", y in 0.." << e.height - 1 << ")\n";
        return false;
    }
    e.stepper.enabled = true;
    e.stepper.x = (*xy)[0];
    e.stepper.y = (*xy)[1];
    // CLI11 checked the traversal names while parsing; a name several kinds have ("simd") is
    // the one of --structure's kind.
    const StructureKind kind = parse_structure(o.structure.structure).value_or(StructureKind::Bvh);
    const auto traversal = [kind](const std::string& name) {
        return parse_traversal(kind, name)
            .value_or(parse_any_traversal(name).value_or(Traversal::Stackless));
    };
    e.stepper.traversal = traversal(o.stepper_traversal);
    if (!o.stepper_compare.empty()) e.stepper.compare = traversal(o.stepper_compare);
    if (!o.stepper_position.empty() && o.stepper_position != "end") {
        const auto n = parse_list<size_t>(o.stepper_position, 1);
        if (!n) {
            std::cerr << "--stepper-position: '" << o.stepper_position
                      << "' is neither a non-negative integer nor 'end'\n";
            return false;
        }
        e.stepper.position = (*n)[0];
    }
    return true;
}

constexpr uint32_t kMaxViewSize = 16384;

}  // namespace

void add_view_command(CLI::App& app, CommandResult& result) {
    auto opts = std::make_shared<ViewCommandOptions>();
    ExplorerOptions& e = opts->explorer;
    CLI::App* cmd = app.add_subcommand(
        "view", "open the explorer: the scene, its BVH node boxes and the structure panels");
    add_scene_argument(*cmd, opts->scene);
    add_build_options(*cmd, opts->build);
    add_structure_options(*cmd, opts->structure, false);
    add_ray_options(*cmd, opts->ray);
    add_threads_option(*cmd, opts->threads);
    cmd->add_option("--build", opts->builds,
                    "build one structure per builder named (comma-separated: " + builder_names() +
                        ") with the build options, side by side; the first is active")
        ->delimiter(',');
    cmd->add_option("--frames", e.frames,
                    "render this many frames, then exit (0 = until the window is closed; "
                    "--headless: " +
                        std::to_string(ExplorerOptions::kHeadlessFrames) + ")")
        ->capture_default_str();
    cmd->add_option("--screenshot", e.screenshot,
                    "write the final frame to this PNG (needs --frames or --headless)");
    cmd->add_option("--depth-min", e.boxes.depth_min, "shallowest node boxes drawn (root = 0)")
        ->capture_default_str();
    cmd->add_option("--depth-max", e.boxes.depth_max, "deepest node boxes drawn")
        ->capture_default_str();
    cmd->add_flag("--leaves-only", e.boxes.leaves_only,
                  "draw only the leaf boxes within the depth range");
    cmd->add_option("--color-by", opts->color_by,
                    "colour the boxes by: depth, sah, prims, epo, visits or phase (epo, visits: "
                    "the Cost lab's measures, with --cost-lab; phase: a gpu-sah tree's, one "
                    "workgroup or many)")
        ->check(CLI::IsMember({"depth", "sah", "prims", "epo", "visits", "phase"}));
    cmd->add_flag(
        "--hide-unselected", e.boxes.hide_unlit,
        "with --select-node: draw only the selected node's subtree (otherwise the rest is dimmed)");
    cmd->add_flag("--wireframe", e.view.wireframe, "draw the triangle edges over the shaded mesh");
    cmd->add_flag("--hide-panels", e.hide_panels,
                  "start with every panel hidden (as after Tab): the whole window is the 3D view");
    cmd->add_option(
        "--select-node", e.select_node,
        "select this node of the active structure (tree view, inspector, highlighted boxes)");
    cmd->add_option("--raytrace", opts->raytrace,
                    "show the CPU ray tracer's image in this mode (" + render_mode_names() + ")");
    cmd->add_option("--tracer", opts->tracer,
                    "the ray-traced view's tracer: a traversal of --structure's kind (default: "
                    "the kind's default), gpu-NAME (traversal NAME's GLSL compute kernel: " +
                        GpuTracer::kernel_names() +
                        "), gpu-dacrt (any kind: divide-and-conquer ray tracing through the GPU "
                        "task pool, no structure traversed) or embree / embree8 (Embree 3's "
                        "rtcIntersect1 / rtcIntersect8, in a build with Embree)");
    cmd->add_flag("--difference", e.difference,
                  "with a gpu-* --tracer: the difference view, the GPU's hits against the CPU's "
                  "per pixel");
    cmd->add_flag("--time-tracers", e.time_tracers,
                  "with --raytrace: trace the view with every tracer of --structure's kind in turn "
                  "(its traversals, GPU kernels, Embree), print each one's Mrays/s and return to "
                  "--tracer (headless: exit when done)");
    CLI::Option* stepper_pixel =
        cmd->add_option("--stepper-pixel", opts->stepper_pixel,
                        "X,Y: open the traversal stepper on the primary ray through this pixel of "
                        "the window (y = 0 at the top; it must lie in the 3D view)");
    std::vector<std::string> traversals;
    for (Traversal t : all_traversals()) traversals.emplace_back(traversal_name(t));
    cmd->add_flag("--predict", e.predict,
                  "predict mode in the Stepper and Replay panels: each decision is asked (with "
                  "its choices) before it is shown, and scored");
    cmd->add_flag("--stepper-diagram", e.stepper.diagram,
                  "with --stepper-pixel: open the Ray diagram panel (the step in the plane through "
                  "the ray)");
    cmd->add_option("--diagram-angle", e.stepper.diagram_angle,
                    "the diagram's plane turned about the ray, in degrees (0: it holds the "
                    "camera's up vector)")
        ->check(CLI::Range(-180.0f, 180.0f));
    cmd->add_option(
        "--diagram-svg", e.stepper.diagram_svg,
        "with --stepper-pixel: write the diagram of the final step as SVG to this file");
    cmd->add_option("--stepper-traversal", opts->stepper_traversal,
                    "stepper: the traversal stepped through (" + all_traversal_names() +
                        "; kd-tree and grid ones run on a kd-tree / grid built for the scene)")
        ->check(CLI::IsMember(traversals))
        ->needs(stepper_pixel)
        ->capture_default_str();
    cmd->add_option("--stepper-compare", opts->stepper_compare,
                    "stepper: a second traversal side by side, in lockstep on the box and "
                    "primitive tests (" +
                        all_traversal_names() + ")")
        ->check(CLI::IsMember(traversals))
        ->needs(stepper_pixel);
    cmd->add_option("--stepper-position", opts->stepper_position,
                    "stepper: events applied (side by side: tests), or 'end' (the default)")
        ->needs(stepper_pixel);
    cmd->add_option(
           "--stepper-orbit", e.stepper.orbit_degrees,
           "stepper: after choosing the ray, turn the camera this many degrees about its target "
           "(a primary ray seen from its own camera is a point)")
        ->check(CLI::Range(-360.0f, 360.0f))
        ->needs(stepper_pixel);
    cmd->add_flag("--stepper-any-hit", e.stepper.any_hit, "stepper: an any-hit (occlusion) query")
        ->needs(stepper_pixel);
    CLI::Option* replay =
        cmd->add_flag("--replay", e.replay.enabled,
                      "open the optimisation replay: record the BHH13 optimisation (--measure, "
                      "--batch, --passes ...) of the active "
                      "structure's tree");
    cmd->add_option("--replay-position", opts->replay_position,
                    "replay: events applied, or 'end' (the default)")
        ->needs(replay);
    CLI::Option* stream = cmd->add_flag(
        "--stream-preview", e.replay.stream,
        "open the Replay panel's streaming preview: insert the scene with BHH15 (--order is "
        "replaced by nearest the "
        "camera first) in chunks while the ray-traced view renders from the tree built so far");
    cmd->add_option("--stream-chunks", e.replay.stream_chunks,
                    "streaming preview: chunks the scene arrives in")
        ->check(CLI::Range(1u, ReplayState::Stream::kMaxChunks))
        ->needs(stream);
    cmd->add_option("--stream-delay", e.replay.stream_delay_ms,
                    "streaming preview: pause after each chunk, in ms")
        ->check(CLI::Range(0.0f, ReplayState::Stream::kMaxDelayMs))
        ->needs(stream);
    cmd->add_option(
           "--stream-stop-after", e.replay.stream_stop_after,
           "streaming preview: stop once this many chunks are in (to look at a partial scene)")
        ->check(CLI::Range(1u, ReplayState::Stream::kMaxChunks))
        ->needs(stream);
    cmd->add_option("--replay-source", opts->replay_source,
                    "replay: 'optimisation' (BHH13 on the active structure, the default) or "
                    "'incremental' (a BHH15 "
                    "build of the scene with --order, --update-growth ...)")
        ->check(CLI::IsMember({"optimisation", "incremental"}))
        ->needs(replay);
    CLI::Option* hybrid =
        cmd->add_option("--hybrid", e.hybrid.rays,
                        "open the Hybrid panel and decide grid or BVH (HKH11) for this many rays")
            ->check(CLI::Range(HybridPanelState::kMinRays, HybridPanelState::kMaxRays));
    cmd->add_flag("--hybrid-verify", e.hybrid.verify,
                  "with --hybrid: also build the BVH and measure both")
        ->needs(hybrid);
    CLI::Option* cost_lab =
        cmd->add_flag("--cost-lab", e.cost_lab.open,
                      "open the Cost lab panel: it measures the active structure (SAH, EPO, a "
                      "traced batch)");
    cmd->add_option("--cost-lab-rays", e.cost_lab.rays,
                    std::string("with --cost-lab: its batch (") + ray_distribution_names() + ")")
        ->check(CLI::IsMember({"primary", "diffuse", "shadow", "random"}))
        ->needs(cost_lab);
    cmd->add_option("--cost-lab-export", e.cost_lab.export_base,
                    "with --cost-lab-sweep: then write the sweep to BASE.json and BASE.csv")
        ->needs(cost_lab);
    cmd->add_option(
           "--cost-lab-sweep", opts->cost_lab_sweep,
           "with --cost-lab: run this sweep of --structure's kind (NAME=LO:HI:STEPS[:log], "
           "once or twice, as `sweep --param`)")
        ->expected(1, 8)
        ->needs(cost_lab);
    std::vector<std::string> kind_names;
    for (StructureKind k : structure_kinds()) kind_names.emplace_back(structure_name(k));
    cmd->add_option("--cost-lab-kinds", opts->cost_lab_kinds,
                    "with --cost-lab-sweep: sweep across these kinds (comma-separated, as "
                    "`sweep --kinds`)")
        ->delimiter(',')
        ->check(CLI::IsMember(kind_names))
        ->needs(cost_lab);
    cmd->add_flag("--cost-lab-gpu", e.cost_lab.gpu,
                  "with --cost-lab: time the batch on the GPU tracer too")
        ->needs(cost_lab);
    cmd->add_option("--cost-lab-rank", opts->cost_lab_rank,
                    "with --cost-lab-gpu: rank the sweep's settings by cpu or gpu time")
        ->check(CLI::IsMember({"cpu", "gpu"}))
        ->needs(cost_lab);
    cmd->add_flag("--cost-lab-nodes", e.cost_lab.nodes,
                  "with --cost-lab: open its predicted-against-measured node shares")
        ->needs(cost_lab);
    cmd->add_flag(
        "--measure-rebuild", e.measure_rebuild,
        "measure: turn auto-rebuild on, change K_T at the second frame, print the time until the "
        "rebuilt structure is on screen and exit (--frames bounds the wait; headless default " +
            std::to_string(ExplorerOptions::kMeasureRebuildFrames) + ")");
    CLI::Option* width = cmd->add_option("--width", e.width, "window / image width in pixels")
                             ->check(CLI::Range(1u, kMaxViewSize))
                             ->capture_default_str();
    CLI::Option* height = cmd->add_option("--height", e.height, "window / image height in pixels")
                              ->check(CLI::Range(1u, kMaxViewSize))
                              ->capture_default_str();
    CLI::Option* lesson = cmd->add_option(
        "--lesson", opts->lesson,
        "open this lesson (README \"Lessons\"): its scene, structure, camera, stepper ray, "
        "traversals and position, replay, view, panels and notes; other options set the rest");
    cmd->add_option("--export", e.export_steps.outputs,
                    "export the stepper's positions (without a ray: the replay's events) "
                    "--export-from N --export-to M, one frame each: a path ending in .gif gives an "
                    "animated GIF, any "
                    "other a folder of numbered PNGs (step-0012.png); repeatable; headless, then "
                    "exit");
    // Not --from / --to: --from is BHH13's starting builder.
    cmd->add_option("--export-from", e.export_steps.from, "with --export: the first position")
        ->capture_default_str();
    cmd->add_option("--export-to", e.export_steps.to,
                    "with --export: the last position (default: the end)");
    cmd->add_option("--export-of", opts->export_of,
                    "with --export: the 3D view, the ray-plane diagram or both side by side")
        ->check(CLI::IsMember({"view", "diagram", "both"}))
        ->capture_default_str();
    cmd->add_option("--export-delay", e.export_steps.delay_cs,
                    "with --export to a GIF: each frame's time in hundredths of a second")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    cmd->add_option("--save-lesson", e.save_lesson,
                    "write the state the other options set up as a lesson file, without a window "
                    "(headless), and exit");
    cmd->add_flag(
        "--no-settings", e.no_settings,
        "neither read nor write the settings in the config folder ($XDG_CONFIG_HOME/accelscope)");
    cmd->add_flag("--headless", e.headless,
                  "no window: render into an offscreen framebuffer with EGL (no display needed)");

    cmd->callback([opts, &result, width, height, lesson] {
        if (const int rc = resolve_build_options(opts->build)) {
            result.exit_code = rc;
            return;
        }
        ExplorerOptions& e = opts->explorer;
        e.size_given = width->count() + height->count() > 0;
        if (!e.save_lesson.empty() || !e.export_steps.outputs.empty()) e.headless = true;
        e.export_steps.of = *parse_export_of(opts->export_of);
        if (lesson->count() && !opts->scene.empty()) {
            std::cerr << "--lesson: the scene comes from the lesson; drop " << opts->scene << "\n";
            result.exit_code = kExitUsage;
            return;
        }
        if (e.boxes.depth_min > e.boxes.depth_max) {
            std::cerr << "depth-min = " << e.boxes.depth_min
                      << " is greater than depth-max = " << e.boxes.depth_max << "\n";
            result.exit_code = kExitUsage;
            return;
        }
        if (!e.screenshot.empty() && !e.headless && e.frames == 0) {
            std::cerr
                << "--screenshot needs --frames N (or --headless): it saves the final frame\n";
            result.exit_code = kExitUsage;
            return;
        }
        if (!e.headless) {
            const char* display = std::getenv("DISPLAY");
            if (!display || !*display) {
                std::cerr
                    << "accelscope view: no display (DISPLAY is not set). The explorer window "
                       "needs an X server: run it on a desktop or under xvfb-run, or pass "
                       "--headless to render offscreen with EGL.\n";
                result.exit_code = kExitFailure;
                return;
            }
        }
        if (!opts->raytrace.empty()) {
            e.raytrace = parse_render_mode(opts->raytrace);
            if (!e.raytrace) {
                std::cerr << "--raytrace: unknown mode '" << opts->raytrace
                          << "' (valid: " << render_mode_names() << ")\n";
                result.exit_code = kExitUsage;
                return;
            }
        }
        if (!resolve_stepper_options(*opts, e) || !resolve_replay_options(*opts, e)) {
            result.exit_code = kExitUsage;
            return;
        }
        AccelBuildParams structure;
        if (const int rc = resolve_structure_options(opts->structure, opts->build, structure)) {
            result.exit_code = rc;
            return;
        }
        if (const int rc = apply_isa_option(opts->ray)) {
            result.exit_code = rc;
            return;
        }
        if (!opts->ray.camera.empty()) {
            // Eye and target are given whole: the scene's bounds play no part.
            e.camera = camera_or_report(opts->ray, Aabb{});
            if (!e.camera) {
                result.exit_code = kExitUsage;
                return;
            }
        }
        if (!opts->tracer.empty()) {
            std::string err;
            std::string gpu_names;
            for (const std::string& g : GpuView::names(structure.kind)) gpu_names += ", " + g;
            if (EmbreeTracers::is_name(opts->tracer))
                err = EmbreeTracers::unavailable(opts->tracer);
            else if (!parse_traversal(structure.kind, opts->tracer) &&
                     !GpuView::request_of(structure.kind, opts->tracer))
                err = "'" + opts->tracer + "' is not a tracer of --structure " +
                      structure_name(structure.kind) +
                      " (valid: " + traversal_names(structure.kind) + gpu_names +
                      ", embree, embree8)";
            if (!err.empty()) {
                std::cerr << "--tracer: " << err << "\n";
                result.exit_code = kExitUsage;
                return;
            }
            e.tracer = opts->tracer;
        }
        if (!opts->color_by.empty()) {
            const char* names[] = {"depth", "sah", "prims", "epo", "visits", "phase"};
            for (int m = 0; m < 6; ++m)
                if (opts->color_by == names[m]) e.boxes.mode = BoxColorMode(m);
            e.boxes.color_by_depth = true;
        }
        // The sweep's specs checked as the panel will resolve them (across kinds: per kind).
        std::vector<AccelBuildParams> bases;
        for (const std::string& name : opts->cost_lab_kinds) {
            e.cost_lab.kinds.push_back(*parse_structure(name));
            bases.push_back(structure);
            bases.back().kind = e.cost_lab.kinds.back();
        }
        if (bases.empty()) bases.push_back(structure);
        for (const std::string& spec : opts->cost_lab_sweep) {
            std::string err;
            const std::optional<SweepParam> p = parse_sweep_param(spec, err);
            if (p) {
                std::vector<std::vector<SweepAxis>> axes;
                std::vector<SweepParam> so_far = e.cost_lab.sweep;
                so_far.push_back(*p);
                err = resolve_sweep_kinds(bases, so_far, axes);
            }
            if (!err.empty()) {
                std::cerr << "--cost-lab-sweep: " << err << "\n";
                result.exit_code = kExitUsage;
                return;
            }
            e.cost_lab.sweep.push_back(*p);
        }
        if (e.cost_lab.sweep.size() > 2) {
            std::cerr << "--cost-lab-sweep: the panel sweeps one or two parameters\n";
            result.exit_code = kExitUsage;
            return;
        }
        e.cost_lab.rank_gpu = opts->cost_lab_rank == "gpu";
        if (e.cost_lab.rank_gpu && !e.cost_lab.gpu) {
            std::cerr << "--cost-lab-rank gpu needs --cost-lab-gpu\n";
            result.exit_code = kExitUsage;
            return;
        }
        if (e.time_tracers && opts->raytrace.empty()) {
            std::cerr << "--time-tracers needs --raytrace MODE (the view it times)\n";
            result.exit_code = kExitUsage;
            return;
        }
        if (e.difference && !GpuView::request_of(structure.kind, opts->tracer)) {
            std::cerr << "--difference needs a GPU --tracer of --structure "
                      << structure_name(structure.kind) << " (";
            const std::vector<std::string> names = GpuView::names(structure.kind);
            for (size_t i = 0; i < names.size(); ++i) std::cerr << (i ? ", " : "") << names[i];
            std::cerr << (names.empty() ? "none" : "") << ")\n";
            result.exit_code = kExitUsage;
            return;
        }
        const ThreadLimit limit(opts->threads);
        e.scene = opts->scene;
        e.params = opts->build.params;
        e.structure = structure;
        for (const std::string& name : opts->builds) {
            const std::optional<BvhBuilder> b = parse_builder(name);
            if (!b) {
                std::cerr << "--build: unknown builder '" << name << "' (valid: " << builder_names()
                          << ")\n";
                result.exit_code = kExitUsage;
                return;
            }
            BvhBuildParams p = e.params;
            p.builder = *b;
            e.builds.push_back(p);
        }
        if (!opts->lesson.empty()) {
            std::string err;
            const std::optional<Lesson> l = read_lesson(opts->lesson, err);
            if (l) err = lesson_to_options(*l, opts->lesson, e);
            if (!err.empty()) {
                std::cerr << "--lesson: " << err << "\n";
                result.exit_code = kExitUsage;
                return;
            }
        }
        e.stop = interrupt_token();
        note_stage("the explorer's frame loop");
        result.exit_code = run_explorer(e);
    });
}

}  // namespace accelscope
