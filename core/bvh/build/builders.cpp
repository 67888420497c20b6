// The table of BVH builders: each row names its builder, says which shared
// parameters its tree reads, and adapts the settings to the builder's own
// Config.
#include "core/bvh/build/builders.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "core/bvh/build/build_binned_sah.h"
#include "core/bvh/build/build_lbvh.h"
#include "core/bvh/build/build_median.h"
#include "core/bvh/build/build_params.h"
#include "core/bvh/build/build_sweep_sah.h"
#include "core/bvh/build/gpu_bvh_backend.h"
#include "core/bvh/insertion/build_incremental.h"
#include "core/bvh/insertion/optimize_tree.h"

namespace accelscope {

namespace {

Bvh median_spatial(const BuildPrims &p, const BvhBuildParams &s, const Executor &e,
                   const JobControl &j, BvhBuildLog *) {
    return build_median_spatial(p, s.top_down(), e, j);
}
Bvh median_object(const BuildPrims &p, const BvhBuildParams &s, const Executor &e,
                  const JobControl &j, BvhBuildLog *) {
    return build_median_object(p, s.top_down(), e, j);
}
Bvh sweep_sah(const BuildPrims &p, const BvhBuildParams &s, const Executor &e, const JobControl &j,
              BvhBuildLog *) {
    return build_sweep_sah(p, s.sah(), e, j);
}
Bvh binned_sah(const BuildPrims &p, const BvhBuildParams &s, const Executor &e, const JobControl &j,
               BvhBuildLog *) {
    return build_binned_sah(p, s.binned_sah(), e, j);
}

Bvh lbvh(const BuildPrims &p, const BvhBuildParams &s, const Executor &e, const JobControl &j,
         BvhBuildLog *) {
    return build_lbvh(p, s.top_down(), e, j);
}

// The registered GPU backend's tree; validate() has checked it can build (an error here, rare:
// a GL error during the build, leaves the tree empty and the message on stderr).
Bvh gpu_build(BvhBuilder b, const BuildPrims &p, const BvhBuildParams &s, const JobControl &j,
              BvhBuildLog *log) {
    Bvh out;
    const GpuBvhBackend *g = gpu_bvh_backend();
    const std::string err = g ? g->build(b, p, s, j, out, log) : gpu_builder_problem(b);
    if (!err.empty()) std::fprintf(stderr, "%s: %s\n", builder_name(b), err.c_str());
    return out;
}
Bvh gpu_lbvh(const BuildPrims &p, const BvhBuildParams &s, const Executor &, const JobControl &j,
             BvhBuildLog *log) {
    return gpu_build(BvhBuilder::GpuLbvh, p, s, j, log);
}
Bvh gpu_sah(const BuildPrims &p, const BvhBuildParams &s, const Executor &, const JobControl &j,
            BvhBuildLog *log) {
    return gpu_build(BvhBuilder::GpuSah, p, s, j, log);
}

// BHH15's own parallel variant is IncrementalParams::parallel; the executor is
// not used.
Bvh incremental(const BuildPrims &p, const BvhBuildParams &s, const Executor &, const JobControl &j,
                BvhBuildLog *log) {
    IncrementalLog il;
    Bvh bvh = build_incremental(p, s.incremental_config(), j, &il);
    if (log) {
        log->initial_seconds = il.insert_seconds;
        log->optimise_seconds = il.update_seconds;
        log->insertions = il.inserted;
        log->conflicts = il.conflicts;
        log->updates = il.updates;
        log->passes = il.passes;
    }
    return bvh;
}

// BHH13: the initial builder's tree (the first 30% of the progress bar), then
// the passes.
Bvh insertion_opt(const BuildPrims &p, const BvhBuildParams &s, const Executor &e,
                  const JobControl &job, BvhBuildLog *log) {
    const auto t0 = std::chrono::steady_clock::now();
    const JobControl first{[&](double f) { job.report(0.3 * f); }, job.stop};
    BvhBuildLog initial_log;
    const Bvh initial = builder_row(s.insertion_from).build(p, s, e, first, &initial_log);
    const double initial_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (job.stopped()) return {};
    const JobControl second{[&](double f) { job.report(0.3 + 0.7 * f); }, job.stop};
    Bvh out = optimize_insertion(initial, p, s.insertion_opt(), second, log);
    if (log) {
        log->initial_seconds = initial_seconds;
        if (builder_row(s.insertion_from).incremental) {
            // The incremental build's own update passes come first.
            log->passes.insert(log->passes.begin(), initial_log.passes.begin(),
                               initial_log.passes.end());
            log->insertions = initial_log.insertions;
            log->updates = initial_log.updates;
        }
    }
    job.report(1.0);
    return out;
}

// In enum order (builder_row indexes by value).
constexpr BuilderRow kRows[] = {
    {.id = BvhBuilder::MedianSpatial,
     .name = "median-spatial",
     .summary = "spatial median: the centroid box cut at the middle of its "
                "longest axis",
     .reads = {.parallel = true},
     .peak_bytes_per_triangle = 80,
     .build = median_spatial},
    {.id = BvhBuilder::MedianObject,
     .name = "median-object",
     .summary = "object median: the centroids ordered on the longest axis, the "
                "list cut in half",
     .reads = {.parallel = true},
     .peak_bytes_per_triangle = 64,
     .build = median_object},
    {.id = BvhBuilder::SweepSah,
     .name = "sweep-sah",
     .summary = "full-sweep SAH over all centroid-sorted positions",
     .reads = {.min_leaf = true, .parallel = true},
     .peak_bytes_per_triangle = 144,
     .build = sweep_sah},
    {.id = BvhBuilder::BinnedSah,
     .name = "binned-sah",
     .summary = "binned SAH (Wald 2007), parallel top levels",
     .reads = {.bins = true, .min_leaf = true, .parallel = true},
     .peak_bytes_per_triangle = 128,
     .build = binned_sah},
    {.id = BvhBuilder::InsertionOpt,
     .name = "insertion-opt",
     .summary = "BHH13: the tree of --from, optimised by removals and re-insertions",
     .seeds_bhh13 = false,
     .insertion = true,
     .peak_bytes_per_triangle = 192,
     .build = insertion_opt},
    {.id = BvhBuilder::Incremental,
     .name = "incremental",
     .summary = "BHH15: primitives inserted one by one, with global BHH13 updates",
     .insertion = true,
     .incremental = true,
     .peak_bytes_per_triangle = 360,
     .build = incremental},
    {.id = BvhBuilder::Lbvh,
     .name = "lbvh",
     .summary = "LBVH (Karras 2012): 30-bit Morton codes, radix tree, leaves "
                "of up to max-leaf",
     .reads = {.parallel = true},
     .peak_bytes_per_triangle = 96,
     .build = lbvh},
    {.id = BvhBuilder::GpuLbvh,
     .name = "gpu-lbvh",
     .summary = "LBVH on the GPU (compute passes: Morton codes, radix sort, Karras radix tree, "
                "boxes bottom-up with atomic flags): the lbvh tree, node for node",
     .gpu = true,
     .peak_bytes_per_triangle = 96,
     .build = gpu_lbvh},
    {.id = BvhBuilder::GpuSah,
     .name = "gpu-sah",
     .summary = "VBHH13: binned SAH on the GPU through a task pool (persistent workgroups; large "
                "nodes binned and partitioned by many at once, small ones by one)",
     .reads = {.bins = true, .min_leaf = true},
     .gpu = true,
     .peak_bytes_per_triangle = 96,
     .build = gpu_sah},
};

constexpr bool in_enum_order() {
    for (size_t i = 0; i < std::size(kRows); ++i)
        if (size_t(kRows[i].id) != i) return false;
    return true;
}
static_assert(in_enum_order(), "builder rows must be in BvhBuilder order");

constexpr std::array<const char *, std::size(kRows)> names_of_rows() {
    std::array<const char *, std::size(kRows)> n{};
    for (size_t i = 0; i < n.size(); ++i) n[i] = kRows[i].name;
    return n;
}

std::string join_names(bool (*keep)(const BuilderRow &)) {
    std::string s;
    for (const BuilderRow &r : kRows)
        if (keep(r)) {
            if (!s.empty()) s += ", ";
            s += r.name;
        }
    return s;
}

}  // namespace

std::span<const BuilderRow> bvh_builders() { return kRows; }

const BuilderRow &builder_row(BvhBuilder b) {
    const size_t i = size_t(b);
    return i < std::size(kRows) ? kRows[i] : kRows[size_t(BvhBuilder::BinnedSah)];
}

const char *builder_name(BvhBuilder b) {
    return size_t(b) < std::size(kRows) ? kRows[size_t(b)].name : "unknown";
}

std::optional<BvhBuilder> parse_builder(std::string_view name) {
    for (const BuilderRow &r : kRows)
        if (name == r.name) return r.id;
    return std::nullopt;
}

std::span<const char *const> builder_name_list() {
    static const std::array<const char *, std::size(kRows)> names = names_of_rows();
    return names;
}

std::string builder_names() {
    return join_names([](const BuilderRow &) { return true; });
}

std::string insertion_from_names() {
    return join_names([](const BuilderRow &r) { return r.seeds_bhh13; });
}

BvhBuilder tree_builder(const BvhBuildParams &p) {
    return p.builder == BvhBuilder::InsertionOpt ? p.insertion_from : p.builder;
}

BvhParamUse param_use(const BvhBuildParams &p) { return builder_row(tree_builder(p)).reads; }

std::string parameter_summary(const BvhBuildParams &p) {
    const BvhParamUse use = param_use(p);
    std::ostringstream s;
    s << "kt " << p.cost.kt << ", ki " << p.cost.ki << ", max-leaf " << p.max_leaf;
    if (use.min_leaf) s << ", min-leaf " << p.min_leaf;
    if (use.bins) s << ", bins " << p.bins;
    s << ", max-depth " << p.max_depth << ", ";
    if (builder_row(tree_builder(p)).gpu)
        s << (p.builder == BvhBuilder::InsertionOpt ? "initial tree on the GPU" : "on the GPU");
    else if (use.parallel)
        s << (p.parallel ? "parallel" : "sequential");
    else
        s << (p.incremental.parallel ? "parallel insertion" : "sequential insertion");
    if (p.builder == BvhBuilder::InsertionOpt) {
        if (p.insertion.parallel_round > 0)
            s << ", parallel passes (rounds of " << p.insertion.parallel_round << ")";
        else
            s << ", sequential passes";
    }
    return s.str();
}

}  // namespace accelscope
