#include "app/cli_common.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "assets/load_scene.h"
#include "assets/procedural.h"
#include "core/bvh/build/build.h"

namespace accelscope {

// --- SCENE --------------------------------------------------------------------------------------

void add_scene_argument(CLI::App& cmd, std::string& spec) {
    std::string help = "scene: a file (";
    for (size_t i = 0; i < supported_extensions().size(); ++i)
        help += (i ? " " : "") + supported_extensions()[i];
    help += "), procedural:NAME[:N] (NAME:";
    for (const auto& p : procedural_scenes()) help += std::string(" ") + p.name;
    help += "), or nothing for the bundled default scene";
    cmd.add_option("scene", spec, help);
}

std::string scene_display_name(const std::string& spec) { return spec.empty() ? "default" : spec; }

std::optional<Scene> load_scene_or_report(const std::string& spec) {
    LoadResult r;
    try {
        ProgressBar bar("load");
        r = load_scene(spec, bar.job());
    } catch (const std::exception& e) {
        // A loader should report errors as values; this catches what slips through (for example a
        // number too large for procedural:NAME:N) so the user still sees which scene failed.
        r.scene.reset();
        r.error = scene_display_name(spec) + ": " + e.what();
    }
    if (r.scene) return std::move(r.scene);
    std::string msg = r.error.empty() ? "could not be loaded" : r.error;
    // Loaders promise "<file>: <problem>"; add the name when a message lacks it.
    const std::string name = scene_display_name(spec);
    if (msg.rfind(name, 0) != 0) msg = name + ": " + msg;
    std::cerr << msg << "\n";
    return std::nullopt;
}

// --- BVH build options --------------------------------------------------------------------------

void add_build_options(CLI::App& cmd, BuildOptions& opts) {
    const std::string group = "BVH build";
    BvhBuildParams& p = opts.params;
    cmd.add_option("--builder", opts.builder, "BVH builder: " + builder_names())
        ->capture_default_str()
        ->group(group);
    cmd.add_option("--kt", p.cost.kt, "SAH cost of one traversal step (K_T)")
        ->capture_default_str()
        ->group(group);
    cmd.add_option("--ki", p.cost.ki, "SAH cost of one ray/triangle test (K_I)")
        ->capture_default_str()
        ->group(group);
    cmd.add_option(
           "--max-leaf", p.max_leaf,
           "most triangles in a leaf (1.." + std::to_string(BvhBuildParams::kMaxLeafLimit) + ")")
        ->capture_default_str()
        ->group(group);
    cmd.add_option("--min-leaf", p.min_leaf,
                   "SAH builders do not split nodes with this many triangles or fewer "
                   "(1..max-leaf)")
        ->capture_default_str()
        ->group(group);
    cmd.add_option(
           "--bins", p.bins,
           "binned SAH: bins per axis (2.." + std::to_string(BvhBuildParams::kMaxBins) + ")")
        ->capture_default_str()
        ->group(group);
    cmd.add_option("--max-depth", p.max_depth,
                   "depth limit; deeper nodes become leaves (1.." +
                       std::to_string(BvhBuildParams::kMaxDepth) + ")")
        ->capture_default_str()
        ->group(group);
    cmd.add_flag("--no-parallel", opts.no_parallel, "build on one thread (no oneTBB tasks)")
        ->group(group);

    const std::string ins = "BVH insertion (insertion-opt, incremental)";
    InsertionOptParams& ip = p.insertion;
    IncrementalParams& inc = p.incremental;
    cmd.add_option("--from", opts.from,
                   "insertion-opt: builder of the initial tree: " + insertion_from_names())
        ->capture_default_str()
        ->group(ins);
    cmd.add_option("--measure", opts.measure,
                   "insertion-opt / incremental updates: node selection: " + measure_names())
        ->capture_default_str()
        ->group(ins);
    cmd.add_option("--batch", ip.batch_fraction,
                   "fraction of the inner nodes updated per pass (0..1]")
        ->capture_default_str()
        ->group(ins);
    cmd.add_option("--batch-count", ip.batch_count,
                   "nodes updated per pass (> 0 overrides --batch)")
        ->capture_default_str()
        ->group(ins);
    cmd.add_option(
           "--passes", ip.max_passes,
           "most optimisation passes (0.." + std::to_string(InsertionOptParams::kMaxPasses) + ")")
        ->capture_default_str()
        ->group(ins);
    cmd.add_option("--min-improvement", ip.min_improvement,
                   "stop when the cost fell by no more than this fraction per sweep (as many nodes "
                   "selected as inner nodes) over the last --window passes")
        ->capture_default_str()
        ->group(ins);
    cmd.add_option("--window", ip.window,
                   "passes of the termination rule (1.." +
                       std::to_string(InsertionOptParams::kMaxWindow) + ")")
        ->capture_default_str()
        ->group(ins);
    cmd.add_option("--time-budget", ip.time_budget_seconds,
                   "seconds after which no new pass starts (0 = no limit)")
        ->capture_default_str()
        ->group(ins);
    cmd.add_option("--seed", ip.seed, "seed of the random measure and the random order")
        ->capture_default_str()
        ->group(ins);
    cmd.add_option("--parallel-round", ip.parallel_round,
                   "insertion-opt: parallel BHH13, the batch in rounds of this many updates whose "
                   "positions "
                   "are searched concurrently (0 = sequential, the paper's order)")
        ->capture_default_str()
        ->group(ins);
    cmd.add_flag("--plain-bhh13", opts.plain_bhh13,
                 "keep every update, also those that raise the cost (the paper's rule; by "
                 "default such an update is rolled back)")
        ->group(ins);
    cmd.add_option("--order", opts.order, "incremental: insertion order: " + order_names())
        ->capture_default_str()
        ->group(ins);
    cmd.add_option("--update-growth", inc.update_growth,
                   "incremental: global update whenever the inserted count grew by this factor "
                   "(0 = only at the end)")
        ->capture_default_str()
        ->group(ins);
    cmd.add_option("--update-passes", inc.update_passes,
                   "incremental: passes of an intermediate global update")
        ->capture_default_str()
        ->group(ins);
    cmd.add_flag("--parallel", inc.parallel,
                 "incremental: search the positions of a batch of primitives concurrently")
        ->group(ins);
    cmd.add_option("--parallel-batch", inc.parallel_batch,
                   "incremental --parallel: primitives searched concurrently (1.." +
                       std::to_string(IncrementalParams::kMaxBatch) + ")")
        ->capture_default_str()
        ->group(ins);
}

int resolve_build_options(BuildOptions& opts) {
    const auto b = parse_builder(opts.builder);
    if (!b) {
        std::cerr << "builder = " << opts.builder
                  << " is not a known builder; valid builders: " << builder_names() << "\n";
        return kExitUsage;
    }
    opts.params.builder = *b;
    opts.params.parallel = !opts.no_parallel;
    const auto from = parse_builder(opts.from);
    if (!from || *from == BvhBuilder::InsertionOpt) {
        std::cerr << "from = " << opts.from
                  << " is not a valid initial builder; valid: " << insertion_from_names() << "\n";
        return kExitUsage;
    }
    opts.params.insertion_from = *from;
    const auto measure = parse_measure(opts.measure);
    if (!measure) {
        std::cerr << "measure = " << opts.measure
                  << " is not a known measure; valid measures: " << measure_names() << "\n";
        return kExitUsage;
    }
    opts.params.insertion.measure = *measure;
    const auto order = parse_order(opts.order);
    if (!order) {
        std::cerr << "order = " << opts.order
                  << " is not a known order; valid orders: " << order_names() << "\n";
        return kExitUsage;
    }
    opts.params.incremental.order = *order;
    opts.params.incremental.seed = opts.params.insertion.seed;
    opts.params.insertion.reject_worse = !opts.plain_bhh13;
    if (const std::string err = validate(opts.params); !err.empty()) {
        std::cerr << err << "\n";
        return kExitUsage;
    }
    return kExitOk;
}

nlohmann::json params_to_json(const BvhBuildParams& p) {
    nlohmann::json j = {{"builder", builder_name(p.builder)},
                        {"kt", p.cost.kt},
                        {"ki", p.cost.ki},
                        {"max_leaf", p.max_leaf},
                        {"min_leaf", p.min_leaf},
                        {"bins", p.bins},
                        {"max_depth", p.max_depth},
                        {"parallel", p.parallel}};
    const bool opt = p.builder == BvhBuilder::InsertionOpt;
    const bool inc = p.builder == BvhBuilder::Incremental ||
                     (opt && p.insertion_from == BvhBuilder::Incremental);
    if (opt || inc) {
        const InsertionOptParams& ip = p.insertion;
        j["insertion"] = {
            {"measure", measure_name(ip.measure)},   {"batch", ip.batch_fraction},
            {"batch_count", ip.batch_count},         {"passes", ip.max_passes},
            {"min_improvement", ip.min_improvement}, {"window", ip.window},
            {"time_budget", ip.time_budget_seconds}, {"seed", ip.seed},
            {"reject_worse", ip.reject_worse},       {"parallel_round", ip.parallel_round}};
        if (opt) j["insertion"]["from"] = builder_name(p.insertion_from);
    }
    if (inc) {
        const IncrementalParams& ic = p.incremental;
        j["incremental"] = {
            {"order", order_name(ic.order)},     {"seed", ic.seed},
            {"update_growth", ic.update_growth}, {"update_passes", ic.update_passes},
            {"parallel", ic.parallel},           {"parallel_batch", ic.parallel_batch}};
    }
    return j;
}

TimedBvh build_bvh_with_progress(const Scene& scene, const BvhBuildParams& params,
                                 BvhBuildLog* log) {
    ProgressBar bar("build");
    const auto t0 = std::chrono::steady_clock::now();
    TimedBvh r;
    r.bvh = build_bvh(scene, params, bar.job(), log);
    r.seconds = seconds_since(t0);
    return r;
}

// --- threads ------------------------------------------------------------------------------------

void add_threads_option(CLI::App& cmd, unsigned& threads) {
    cmd.add_option("--threads", threads,
                   "worker threads (1.." + std::to_string(max_threads()) +
                       "; default: all hardware threads)")
        ->check(CLI::Range(1u, max_threads()));
}

unsigned max_threads() {
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    return 4 * hw;
}

unsigned effective_threads() {
    return unsigned(
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

ThreadLimit::ThreadLimit(unsigned threads) {
    if (threads > 0)
        control_ = std::make_unique<tbb::global_control>(
            tbb::global_control::max_allowed_parallelism, threads);
}

ThreadLimit::~ThreadLimit() = default;

// --- progress -----------------------------------------------------------------------------------

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), enabled_(isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() { finish(); }

JobControl ProgressBar::job(std::stop_token stop) {
    JobControl j;
    if (enabled_) j.progress = [this](double f) { update(f); };
    j.stop = std::move(stop);
    return j;
}

void ProgressBar::update(double fraction) {
    if (!enabled_) return;
    // Workers call this concurrently; one draws, the others return at once instead of waiting.
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    const auto now = std::chrono::steady_clock::now();
    const int permille = int(std::clamp(fraction, 0.0, 1.0) * 1000.0);
    if (permille == last_permille_) return;
    if (permille < 1000 && drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    last_permille_ = permille;
    draw(permille / 1000.0);
}

void ProgressBar::draw(double fraction) {
    constexpr int kWidth = 30;
    const int filled = int(fraction * kWidth);
    std::string bar(size_t(filled), '#');
    bar.append(size_t(kWidth - filled), '-');
    std::fprintf(stderr, "\r%s [%s] %5.1f%%", label_.c_str(), bar.c_str(), fraction * 100.0);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish() {
    std::lock_guard lock(mutex_);
    if (!drawn_) return;
    std::fputs("\r\033[K", stderr);  // erase the bar so the report starts on a clean line
    std::fflush(stderr);
    drawn_ = false;
    last_permille_ = -1;
}

// --- reports ------------------------------------------------------------------------------------

bool write_json_file(const std::string& path, const nlohmann::json& j) {
    std::ofstream out(path);
    if (!out) {
        std::cerr << path << ": cannot open for writing\n";
        return false;
    }
    out << j.dump(2) << "\n";
    out.close();
    if (!out) {
        std::cerr << path << ": write failed\n";
        return false;
    }
    return true;
}

nlohmann::json vec3_to_json(const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

uint64_t peak_rss_bytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return uint64_t(usage.ru_maxrss) * 1024u;  // Linux reports kilobytes
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace accelscope
