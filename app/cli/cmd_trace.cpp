// `accelscope trace [SCENE] (--pixel X,Y [--width W --height H] | --ray ox,oy,oz,dx,dy,dz)
//  [build options] [--structure bvh|kdtree|grid] [--traversal NAME] [--any-hit] [--json OUT]`
//
// Traces one ray through the structure and prints every step event the traversal reports
// (docs/algorithms.md section 9), one per line, then a summary. The events come from EventRecorder
// and the summary counters from a second pass with CountingObserver, so the listing, the heatmaps
// and the statistics are seen to agree. --pixel takes the ray of the benchmark camera through that
// pixel (the ray `render` and `bench` trace there); --ray takes origin and direction as given
// (not normalised: t is measured in units of the direction's length), t in [0, inf).
#include <bit>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli/cli_common.h"
#include "app/cli/cli_ray_options.h"
#include "app/cli/cli_structure.h"
#include "app/cli/commands.h"
#include "app/cli/parse_list.h"
#include "core/accel/structure_kinds.h"
#include "core/observer/event_names.h"
#include "core/observer/event_recorder.h"
#include "core/render/camera.h"
#include "core/render/render_settings.h"
#include "core/stepper/step_explanation.h"

namespace accelscope {

namespace {

struct TraceOptions {
    std::string scene;
    BuildOptions build;
    StructureOptions structure;
    RayOptions tracing;  // --isa, --camera (for --pixel)
    std::string pixel;   // "X,Y"
    uint32_t width = RenderSettings{}.width, height = RenderSettings{}.height;
    std::string ray;  // "ox,oy,oz,dx,dy,dz"
    bool any_hit = false;
    std::string json_out;
};

struct ChosenRay {
    Ray ray;
    bool from_pixel = false;
    uint32_t x = 0, y = 0;
};

// Checks --pixel / --ray before anything is loaded; prints "--option: problem" and returns false.
bool parse_ray_options(const TraceOptions& o, ChosenRay& out) {
    if (o.pixel.empty() && o.ray.empty()) {
        std::cerr << "trace: give the ray with --pixel X,Y or --ray ox,oy,oz,dx,dy,dz\n";
        return false;
    }
    if (!o.pixel.empty()) {
        const auto xy = parse_list<uint32_t>(o.pixel, 2);
        if (!xy) {
            std::cerr << "--pixel: '" << o.pixel
                      << "' is not X,Y (two non-negative integers separated by a comma)\n";
            return false;
        }
        if ((*xy)[0] >= o.width || (*xy)[1] >= o.height) {
            std::cerr << "--pixel: " << (*xy)[0] << "," << (*xy)[1] << " lies outside the "
                      << o.width << " x " << o.height << " image (x in 0.." << o.width - 1
                      << ", y in 0.." << o.height - 1 << "; see --width, --height)\n";
            return false;
        }
        out.from_pixel = true;
        out.x = (*xy)[0];
        out.y = (*xy)[1];
        return true;
    }
    const auto v = parse_list<float>(o.ray, 6);
    if (!v) {
        std::cerr << "--ray: '" << o.ray
                  << "' is not ox,oy,oz,dx,dy,dz (six numbers separated by commas)\n";
        return false;
    }
    for (float f : *v)
        if (!std::isfinite(f)) {
            std::cerr << "--ray: '" << o.ray << "' has a value that is not finite\n";
            return false;
        }
    out.ray.origin = glm::vec3((*v)[0], (*v)[1], (*v)[2]);
    out.ray.dir = glm::vec3((*v)[3], (*v)[4], (*v)[5]);
    if (out.ray.dir == glm::vec3(0.0f)) {
        std::cerr << "--ray: the direction (" << (*v)[3] << ", " << (*v)[4] << ", " << (*v)[5]
                  << ") is zero\n";
        return false;
    }
    return true;
}

// JSON has no infinity: a missing bound (t = inf) is written as null.
nlohmann::json t_json(float t) { return std::isfinite(t) ? nlohmann::json(t) : nlohmann::json(); }

std::string t_text(float t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7g", double(t));
    return buf;
}

// One event as a JSON object; `step` is the number of node_enter events up to and including it.
nlohmann::json event_to_json(const Event& e, size_t index, uint64_t step) {
    nlohmann::json j = {{"index", index}, {"step", step}, {"type", event_type_name(e.type)}};
    switch (e.type) {
        case EventType::NodeEnter:
            j["node"] = e.node;
            j["state"] = visit_state_name(static_cast<VisitState>(e.state));
            break;
        case EventType::BoxTest:
            j["node"] = e.node;
            j["t_enter"] = t_json(e.a);
            j["t_exit"] = t_json(e.b);
            j["hit"] = e.flag != 0;
            break;
        case EventType::PrimTest:
            j["prim"] = e.node;
            j["hit"] = e.flag != 0;
            if (e.flag) j["t"] = t_json(e.a);
            break;
        case EventType::StackPush:
        case EventType::StackPop:
            j["node"] = e.node;
            j["t_enter"] = t_json(e.a);
            j["stack_size"] = e.state;
            break;
        case EventType::LeafVisit:
            j["node"] = e.node;
            break;
        case EventType::IntervalChange:
            j["t_min"] = t_json(e.a);
            j["t_max"] = t_json(e.b);
            break;
        case EventType::KdCaseTaken:
            j["node"] = e.node;
            j["case"] = kd_case_name(static_cast<KdCase>(e.state));
            break;
        case EventType::WideLanes: {
            const WideLanes w = wide_lanes_of(e);
            j["node"] = e.node;
            j["width"] = w.width;
            j["lanes_used"] = w.used;
            j["lanes_hit"] = w.hit;
            j["order"] = std::vector<int>(w.order, w.order + w.hit_count());
            j["by_distance"] = w.by_distance;
            break;
        }
        default:
            j["node"] = e.node;
            break;  // not emitted by traversals
    }
    return j;
}

void print_event(const Event& e, size_t index, uint64_t step) {
    std::string node = std::to_string(e.node), details;
    switch (e.type) {
        case EventType::NodeEnter:
            details = std::string("state ") + visit_state_name(static_cast<VisitState>(e.state));
            break;
        case EventType::BoxTest:
            details = "t [" + t_text(e.a) + ", " + t_text(e.b) + "] " + (e.flag ? "hit" : "miss");
            break;
        case EventType::PrimTest:
            details = e.flag ? "hit t " + t_text(e.a) : "miss";
            break;
        case EventType::StackPush:
        case EventType::StackPop:
            details = "t_enter " + t_text(e.a) + ", stack size " + std::to_string(e.state);
            break;
        case EventType::IntervalChange:
            node = "-";
            details = "t [" + t_text(e.a) + ", " + t_text(e.b) + "]";
            break;
        case EventType::KdCaseTaken:
            details = std::string("case ") + kd_case_name(static_cast<KdCase>(e.state));
            break;
        case EventType::WideLanes: {
            const WideLanes w = wide_lanes_of(e);
            details = "hit " + std::to_string(w.hit_count()) + " of " +
                      std::to_string(std::popcount(unsigned(w.used))) + " lanes, order";
            for (int i = 0; i < w.hit_count(); ++i) details += " " + std::to_string(w.order[i]);
            break;
        }
        default:
            break;
    }
    std::printf("%6zu %5llu  %-15s %9s%s%s\n", index, static_cast<unsigned long long>(step),
                event_type_name(e.type), node.c_str(), details.empty() ? "" : "  ",
                details.c_str());
}

int run_trace(const TraceOptions& o) {
    TraceOptions opts = o;
    AccelBuildParams params;
    Traversal traversal = Traversal::Stack;
    if (const int rc = resolve_build_options(opts.build)) return rc;
    if (const int rc = resolve_structure_options(opts.structure, opts.build, params, &traversal))
        return rc;
    ChosenRay chosen;
    if (!parse_ray_options(opts, chosen)) return kExitUsage;
    if (const int rc = apply_isa_option(opts.tracing)) return rc;
    if (const std::string err = check_camera_option(opts.tracing.camera); !err.empty()) {
        std::cerr << err << "\n";
        return kExitUsage;
    }

    const auto scene = load_scene_or_report(opts.scene);
    if (!scene) return kExitFailure;
    if (chosen.from_pixel) {
        if (scene->size() == 0) {
            // The benchmark camera is defined by the scene bounds, which an empty scene lacks.
            std::cerr << scene_display_name(opts.scene)
                      << ": no triangles, so no camera for --pixel\n";
            return kExitFailure;
        }
        chosen.ray = CameraRays(*camera_or_report(opts.tracing, scene->bounds), opts.width,
                                opts.height)(chosen.x, chosen.y);
    }
    const Ray& ray = chosen.ray;
    if (const int fits = check_build_memory_or_report(*scene, params)) return fits;
    const TimedAccel built = build_accel_with_progress(*scene, params);
    if (interrupted()) return kExitInterrupted;  // run_cli says so
    const AccelStats stats = compute_accel_stats(built.accel, cost_of(params));
    const Triangle* tris = scene->triangles.data();

    // The recorded pass and the counting pass run the same traversal on the same ray.
    EventRecorder rec;
    CountingObserver count;
    Hit hit;
    bool any = false;
    if (opts.any_hit) {
        any = intersect_any(built.accel, traversal, tris, ray, rec);
        intersect_any(built.accel, traversal, tris, ray, count);
        // The primitive that stopped the traversal is the last one tested (and it hit).
        if (any && !rec.events.empty() && rec.events.back().type == EventType::PrimTest) {
            hit.prim = rec.events.back().node;
            hit.t = rec.events.back().a;
        }
    } else {
        any = intersect_closest(built.accel, traversal, tris, ray, hit, rec);
        Hit again;
        intersect_closest(built.accel, traversal, tris, ray, again, count);
    }
    uint64_t pushes = 0, pops = 0;
    for (const Event& e : rec.events) {
        pushes += e.type == EventType::StackPush;
        pops += e.type == EventType::StackPop;
    }

    std::printf("scene      %s (%zu triangles)\n", scene_display_name(opts.scene).c_str(),
                scene->size());
    std::printf("structure  %s, %llu nodes, built in %.4f s\n",
                structure_label(params, built.accel).c_str(),
                static_cast<unsigned long long>(stats.nodes), built.seconds);
    if (chosen.from_pixel)
        std::printf("ray        pixel %u,%u of %u x %u (%s camera)\n", chosen.x, chosen.y,
                    opts.width, opts.height,
                    opts.tracing.camera.empty() ? "benchmark" : "--camera");
    std::printf("ray        origin (%s, %s, %s) dir (%s, %s, %s) t [%s, %s]\n",
                t_text(ray.origin.x).c_str(), t_text(ray.origin.y).c_str(),
                t_text(ray.origin.z).c_str(), t_text(ray.dir.x).c_str(), t_text(ray.dir.y).c_str(),
                t_text(ray.dir.z).c_str(), t_text(ray.tmin).c_str(), t_text(ray.tmax).c_str());
    std::printf("traversal  %s, %s\n\n", traversal_name(traversal),
                opts.any_hit ? "any hit" : "closest hit");
    std::printf("%6s %5s  %-15s %9s  %s\n", "event", "step", "type", "node", "details");
    nlohmann::json events = nlohmann::json::array();
    uint64_t step = 0;
    for (size_t i = 0; i < rec.events.size(); ++i) {
        const Event& e = rec.events[i];
        step += e.type == EventType::NodeEnter;
        print_event(e, i, step);
        if (!opts.json_out.empty()) events.push_back(event_to_json(e, i, step));
    }
    std::printf(
        "\nsummary    %llu steps, %llu box tests, %llu prim tests, %llu leaves, "
        "%llu pushes, %llu pops, %zu events\n",
        static_cast<unsigned long long>(count.steps),
        static_cast<unsigned long long>(count.box_tests),
        static_cast<unsigned long long>(count.prim_tests),
        static_cast<unsigned long long>(count.leaves), static_cast<unsigned long long>(pushes),
        static_cast<unsigned long long>(pops), rec.events.size());
    if (any)
        std::printf("hit        prim %u, t %s\n", hit.prim, t_text(hit.t).c_str());
    else
        std::printf("hit        none\n");

    if (opts.json_out.empty()) return kExitOk;
    nlohmann::json summary = {
        {"events", rec.events.size()},
        {"steps", count.steps},
        {"box_tests", count.box_tests},
        {"prim_tests", count.prim_tests},
        {"leaves", count.leaves},
        {"stack_pushes", pushes},
        {"stack_pops", pops},
        {"hit", any},
        {"prim", any ? nlohmann::json(hit.prim) : nlohmann::json()},
        {"t", any ? t_json(hit.t) : nlohmann::json()},
    };
    nlohmann::json j = {
        {"scene", scene_display_name(opts.scene)},
        {"triangles", scene->size()},
        {"structure", structure_name(params.kind)},
        {"builder", built_by_bvh_builder(params.kind)
                        ? nlohmann::json(builder_name(params.bvh.builder))
                        : nlohmann::json()},
        {"params", accel_params_to_json(params)},
        {"nodes", stats.nodes},
        {"traversal", traversal_name(traversal)},
        {"any_hit", opts.any_hit},
        {"ray",
         {{"origin", vec3_to_json(ray.origin)},
          {"dir", vec3_to_json(ray.dir)},
          {"tmin", t_json(ray.tmin)},
          {"tmax", t_json(ray.tmax)}}},
        {"events", std::move(events)},
        {"summary", std::move(summary)},
    };
    if (chosen.from_pixel)
        j["pixel"] = {
            {"x", chosen.x}, {"y", chosen.y}, {"width", opts.width}, {"height", opts.height}};
    if (!write_json_file(opts.json_out, j)) return kExitFailure;
    return kExitOk;
}

}  // namespace

void add_trace_command(CLI::App& app, CommandResult& result) {
    auto opts = std::make_shared<TraceOptions>();
    CLI::App* cmd = app.add_subcommand(
        "trace", "trace one ray and print every traversal step event (text, or --json)");
    add_scene_argument(*cmd, opts->scene);
    CLI::Option* pixel =
        cmd->add_option("--pixel", opts->pixel,
                        "X,Y: the benchmark camera's ray through this pixel (y = 0 at the top)");
    cmd->add_option("--width", opts->width, "with --pixel: image width in pixels")
        ->check(CLI::Range(1u, RenderSettings::kMaxSize))
        ->needs(pixel)
        ->capture_default_str();
    cmd->add_option("--height", opts->height, "with --pixel: image height in pixels")
        ->check(CLI::Range(1u, RenderSettings::kMaxSize))
        ->needs(pixel)
        ->capture_default_str();
    cmd->add_option("--ray", opts->ray,
                    "ox,oy,oz,dx,dy,dz: origin and (non-zero) direction, t in [0, inf)")
        ->excludes(pixel);
    add_build_options(*cmd, opts->build);
    add_structure_options(*cmd, opts->structure, true);
    add_ray_options(*cmd, opts->tracing);
    cmd->add_flag("--any-hit", opts->any_hit,
                  "any-hit (occlusion) query: stop at the first primitive hit");
    cmd->add_option("--json", opts->json_out, "also write the events and summary as JSON here");
    cmd->callback([opts, &result] { result.exit_code = run_trace(*opts); });
}

}  // namespace accelscope
