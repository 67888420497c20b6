#include "core/bvh/build/bvh_param_table.h"

#include <sstream>

#include "core/bvh/build/builders.h"
#include "core/bvh/build/gpu_bvh_backend.h"
#include "core/cost/sah_cost_params.h"

namespace accelscope {

namespace {

using P = BvhBuildParams;

bool opt(const void* o) { return static_cast<const P*>(o)->builder == BvhBuilder::InsertionOpt; }
bool uses_insertion(const void* o) {
    const P& p = *static_cast<const P*>(o);
    return builder_row(p.builder).insertion;
}
bool uses_incremental(const void* o) {
    return builder_row(tree_builder(*static_cast<const P*>(o))).incremental;
}

std::span<const ParamRow> shared_rows() {
    static const ParamRow rows[] = {
        param<P>([](P & p) -> auto& { return p.builder; },
                 {.key = "builder",
                  .flag = "builder",
                  .label = "builder",
                  .help = "BVH builder",
                  .choices = builder_name_list}),
        sah_kt_row<P>(true),
        sah_ki_row<P>(true),
        param<P>([](P & p) -> auto& { return p.max_leaf; },
                 {.key = "max_leaf",
                  .flag = "max-leaf",
                  .label = "max leaf",
                  .help = "most triangles in a leaf",
                  .lo = 1,
                  .hi = P::kMaxLeafLimit}),
        param<P>(
            [](P & p) -> auto& { return p.min_leaf; },
            {.key = "min_leaf",
             .flag = "min-leaf",
             .label = "min leaf",
             .help = "SAH builders do not split nodes with this many triangles or fewer",
             .lo = 1,
             .hi_key = "max_leaf",
             .used = [](const void* o) { return param_use(*static_cast<const P*>(o)).min_leaf; }}),
        param<P>([](P & p) -> auto& { return p.bins; },
                 {.key = "bins",
                  .flag = "bins",
                  .label = "bins",
                  .help = "binned SAH: bins per axis",
                  .lo = 2,
                  .hi = P::kMaxBins,
                  .used = [](const void* o) { return param_use(*static_cast<const P*>(o)).bins; }}),
        param<P>([](P & p) -> auto& { return p.max_depth; },
                 {.key = "max_depth",
                  .flag = "max-depth",
                  .label = "max depth",
                  .help = "depth limit; deeper nodes become leaves",
                  .lo = 1,
                  .hi = P::kMaxDepth}),
        param<P>(
            [](P & p) -> auto& { return p.parallel; },
            {.key = "parallel",
             .flag = "no-parallel",
             .label = "parallel",
             .help = "build on one thread (no oneTBB tasks)",
             .negated_flag = true,
             .used = [](const void* o) { return param_use(*static_cast<const P*>(o)).parallel; }}),
    };
    return rows;
}

std::span<const ParamRow> from_rows() {
    static const ParamRow rows[] = {
        param<P>([](P & p) -> auto& { return p.insertion_from; },
                 {.key = "from",
                  .flag = "from",
                  .label = "from",
                  .help = "insertion-opt: builder of the initial tree",
                  .choices = builder_name_list,
                  .allowed = [](uint8_t b) { return builder_row(BvhBuilder(b)).seeds_bhh13; }}),
    };
    return rows;
}

}  // namespace

std::span<const ParamRow> incremental_param_rows() {
    using I = IncrementalParams;
    static const ParamRow rows[] = {
        param<I>([](I & p) -> auto& { return p.order; },
                 {.key = "order",
                  .flag = "order",
                  .label = "order",
                  .help = "incremental: insertion order",
                  .choices = order_name_list}),
        param<I>([](I & p) -> auto& { return p.seed; },
                 {.key = "seed",
                  .label = "seed",
                  .help = "seed of the random order",
                  .lo = 0,
                  .hi = 1.8446744073709552e19,
                  .used =
                      [](const void* o) {
                          return static_cast<const I*>(o)->order == InsertionOrder::Random;
                      }}),
        param<I>([](I & p) -> auto& { return p.update_growth; },
                 {.key = "update_growth",
                  .flag = "update-growth",
                  .label = "update growth",
                  .help = "incremental: global update whenever the inserted count grew by this "
                          "factor",
                  .lo = I::kMinGrowth,
                  .hi = I::kMaxGrowth,
                  .zero_means = "only at the end",
                  .ui_speed = 0.05f,
                  .ui_format = "%.2f"}),
        param<I>([](I & p) -> auto& { return p.update_passes; },
                 {.key = "update_passes",
                  .flag = "update-passes",
                  .label = "update passes",
                  .help = "incremental: passes of an intermediate global update",
                  .lo = 0,
                  .hi = InsertionOptParams::kMaxPasses}),
        param<I>([](I & p) -> auto& { return p.parallel; },
                 {.key = "parallel",
                  .flag = "parallel",
                  .label = "parallel insertion",
                  .help = "incremental: search the positions of a batch of primitives "
                          "concurrently"}),
        param<I>([](I & p) -> auto& { return p.parallel_batch; },
                 {.key = "parallel_batch",
                  .flag = "parallel-batch",
                  .label = "parallel batch",
                  .help = "incremental --parallel: primitives searched concurrently",
                  .lo = 1,
                  .hi = I::kMaxBatch,
                  .used = [](const void* o) { return static_cast<const I*>(o)->parallel; }}),
    };
    return rows;
}

std::span<const ParamRow> insertion_opt_param_rows() {
    using O = InsertionOptParams;
    static const ParamRow rows[] = {
        param<O>([](O & p) -> auto& { return p.measure; },
                 {.key = "measure",
                  .flag = "measure",
                  .label = "measure",
                  .help = "insertion-opt / incremental updates: node selection",
                  .choices = measure_name_list}),
        param<O>([](O & p) -> auto& { return p.batch_fraction; },
                 {.key = "batch",
                  .flag = "batch",
                  .label = "batch %",
                  .help = "fraction of the inner nodes updated per pass",
                  .lo = 0.0,
                  .hi = 1.0,
                  .lo_open = true,
                  .used = [](const void* o) { return static_cast<const O*>(o)->batch_count == 0; },
                  .check_unused = false,
                  .ui_scale = 100.0f,
                  .ui_speed = 0.05f}),
        param<O>([](O & p) -> auto& { return p.batch_count; },
                 {.key = "batch_count",
                  .flag = "batch-count",
                  .label = "batch count",
                  .help = "nodes updated per pass (> 0 overrides --batch)",
                  .lo = 0,
                  .hi = 4294967295.0}),
        param<O>([](O & p) -> auto& { return p.max_passes; },
                 {.key = "passes",
                  .flag = "passes",
                  .label = "max passes",
                  .help = "most optimisation passes",
                  .lo = 0,
                  .hi = O::kMaxPasses}),
        param<O>([](O & p) -> auto& { return p.min_improvement; },
                 {.key = "min_improvement",
                  .flag = "min-improvement",
                  .label = "min improvement",
                  .help = "stop when the cost fell by no more than this fraction per sweep (as "
                          "many nodes selected as inner nodes) over the last --window passes",
                  .lo = 0.0,
                  .hi = 1.0,
                  .ui_speed = 0.001f,
                  .ui_format = "%.4f"}),
        param<O>([](O & p) -> auto& { return p.window; },
                 {.key = "window",
                  .flag = "window",
                  .label = "window",
                  .help = "passes of the termination rule",
                  .lo = 1,
                  .hi = O::kMaxWindow}),
        param<O>([](O & p) -> auto& { return p.time_budget_seconds; },
                 {.key = "time_budget",
                  .flag = "time-budget",
                  .label = "time budget s",
                  .help = "seconds after which no new pass starts (0 = no limit)",
                  .lo = 0.0,
                  .hi = 1e9,
                  .ui_speed = 0.1f,
                  .ui_format = "%.1f"}),
        param<O>([](O & p) -> auto& { return p.seed; },
                 {.key = "seed",
                  .flag = "seed",
                  .label = "measure seed",
                  .help = "seed of the random measure and the random order",
                  .lo = 0,
                  .hi = 1.8446744073709552e19}),
        param<O>([](O & p) -> auto& { return p.reject_worse; },
                 {.key = "reject_worse",
                  .flag = "plain-bhh13",
                  .label = "reject worse updates",
                  .help = "keep every update, also those that raise the cost (the paper's rule; "
                          "by default such an update is rolled back)",
                  .negated_flag = true}),
        param<O>([](O & p) -> auto& { return p.parallel_round; },
                 {.key = "parallel_round",
                  .flag = "parallel-round",
                  .label = "parallel round",
                  .help = "insertion-opt: parallel BHH13, the batch in rounds of this many "
                          "updates whose positions are searched concurrently (0 = sequential, "
                          "the paper's order)",
                  .lo = 0,
                  .hi = O::kMaxRound}),
    };
    return rows;
}

std::span<const ParamSection> bvh_param_sections() {
    static const char* const kInsertionGroup = "BVH insertion (insertion-opt, incremental)";
    static const ParamSection sections[] = {
        {shared_rows(), nullptr, nullptr, nullptr, "BVH build", nullptr},
        {from_rows(), nullptr, opt, "insertion", kInsertionGroup, "BHH13 parameters"},
        {insertion_opt_param_rows(),
         [](void* o) -> void* { return &static_cast<P*>(o)->insertion; }, uses_insertion,
         "insertion", kInsertionGroup, "BHH13 parameters"},
        {incremental_param_rows(),
         [](void* o) -> void* { return &static_cast<P*>(o)->incremental; }, uses_incremental,
         "incremental", kInsertionGroup, "BHH15 parameters"},
    };
    return sections;
}

std::string validate(const BvhBuildParams& p) {
    if (std::string err = validate_params(bvh_param_sections(), &p); !err.empty()) return err;
    if (tree_builder(p) == BvhBuilder::GpuSah && p.bins > kGpuSahMaxBins)
        return "--bins " + std::to_string(p.bins) + " is outside gpu-sah's range [2, " +
               std::to_string(kGpuSahMaxBins) + "] (its bins live in a workgroup's shared memory)";
    if (builder_row(tree_builder(p)).gpu) return gpu_builder_problem(tree_builder(p));
    return {};
}
std::string validate(const InsertionOptParams& p) {
    return validate_params(insertion_opt_param_rows(), &p);
}
std::string validate(const IncrementalParams& p) {
    return validate_params(incremental_param_rows(), &p);
}

}  // namespace accelscope
