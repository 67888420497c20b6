#pragma once
// Parameter sweeps of the cost lab (issue 17; docs/algorithms.md section 1.1): one or two build
// or cost parameters of a structure kind varied over a range, every setting built, its SAH cost
// and EPO predicted (with fixed evaluation constants, so they compare trees, not constants) and
// a ray batch traced and timed; then the best setting (least time per ray) and how well each
// predictor correlates with the measured time. The CLI's `sweep` and the Cost lab panel run it.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/accel/accel_build.h"
#include "core/cost/measured_cost.h"
#include "core/job.h"
#include "core/params/param_table.h"

namespace accelscope {

// "kt=0.5:4:8": 8 values from 0.5 to 4 (evenly; ":log" appended: evenly in log scale).
// "grid.lambda=1:8:8": a parameter of one kind only, in a sweep across kinds.
struct SweepParam {
    std::string kind;  // "" : every kind of the sweep that uses the parameter
    std::string name;
    double lo = 0.0, hi = 0.0;
    uint32_t steps = 1;
    bool log = false;
};
std::optional<SweepParam> parse_sweep_param(std::string_view spec, std::string& error);

// A parameter of the kind resolved to its table row, with the values to try (integer rows:
// rounded and without repeats; every value inside the row's range, LO <= HI, LO > 0 on a log
// scale and 1..64 steps, or an error).
struct SweepAxis {
    std::string name;
    const ParamRow* row = nullptr;
    const ParamSection* section = nullptr;
    std::vector<double> values;
};
// A name in several sections (the BHH13 and BHH15 seeds) resolves to the one `base` uses; a
// parameter `base` does not use (bins of a median build) is an error.
std::string resolve_sweep_axis(const AccelBuildParams& base, const SweepParam& p, SweepAxis& out);
// The names a sweep accepts for a kind ("kt, ki, max-leaf, ..."), and those `base` uses.
std::string sweep_param_names(StructureKind kind);
std::vector<std::string> sweep_params_used(const AccelBuildParams& base);

struct SweepSetting {
    std::vector<double> values;  // per axis
    AccelBuildParams params;
    std::string error;  // not built: the combination is invalid (the message says why)
    double build_seconds = 0.0;
    double sah_cost = 0.0;      // with the evaluation constants
    std::optional<double> epo;  // BVH kinds
    MeasuredCost measured;
    std::optional<double> gpu_seconds;  // the batch on the GPU tracer (SweepRequest::gpu)
    std::string gpu_error;              // why it was not timed there
    std::optional<double> gpu_ns_per_ray() const;
};

// Which measured time a sweep ranks its settings by and correlates the predictors with.
enum class SweepClock : uint8_t { Cpu, Gpu };
// The setting's time per ray by that clock (nullopt: not measured, or the setting is invalid).
std::optional<double> setting_ns_per_ray(const SweepSetting& s, SweepClock clock);

struct SweepCorrelation {
    std::optional<double> pearson, spearman;
};

// Each predictor against one clock's time per ray over the valid settings; the combined
// (1 - w) SAH + w EPO at the w in [0, 1] (steps of 0.01) that correlates best (Pearson).
struct SweepCorrelations {
    SweepCorrelation sah, epo, combined;
    double combined_w = 0.0;
};
SweepCorrelations correlate_settings(const std::vector<const SweepSetting*>& settings,
                                     SweepClock clock);

struct SweepResult {
    SweepSetting defaults;  // the base parameters, measured the same way
    std::vector<SweepSetting> settings;
    SweepClock ranked_by = SweepClock::Cpu;
    std::optional<size_t> best;  // the valid setting of least time per ray by ranked_by
    SweepCorrelations cpu, gpu;  // gpu: empty unless the GPU timed the settings
};

// Times a batch on the GPU (the app's, in a GL context on the thread the sweep runs on or one it
// hands the work to): the seconds of one trace of the batch, or an error.
using GpuBatchTimer = std::function<std::string(const Accel&, const RayBatch&, double& seconds)>;

struct SweepRequest {
    const Scene* scene = nullptr;
    AccelBuildParams base;
    Traversal traversal = Traversal::Stack;
    std::vector<SweepAxis> axes;  // one or two
    RayBatch batch;
    uint32_t repeat = 5;
    bool epo = true;
    SahCost eval_cost;                     // the constants SAH and EPO are evaluated with
    GpuBatchTimer gpu;                     // set: every setting is timed on the GPU too
    SweepClock rank_by = SweepClock::Cpu;  // Gpu needs `gpu`
};

// Runs every setting in order (the first axis slowest); on_setting is called after each (and
// after the defaults, with index -1). No axes: the defaults only (one setting). A stopped job
// returns what was done.
SweepResult run_sweep(const SweepRequest& request, const JobControl& job = {},
                      const std::function<void(int index, const SweepSetting&)>& on_setting = {});

// The best setting and the correlations of a result's settings (run_sweep's last step; the
// panel's partial results too).
void correlate_sweep(SweepResult& r);

// A sweep across kinds: one request per kind (each with its own base, traversal and axes; the
// same scene, batch, repeat and evaluation constants), run in order. `best` is the fastest
// setting over all kinds; `pooled` correlates every kind's settings together (does the
// predictor rank the kinds as the rays do?).
struct SweepAcrossResult {
    std::vector<SweepResult> parts;
    std::optional<std::pair<size_t, size_t>> best;  // part, setting
    SweepCorrelations pooled_cpu, pooled_gpu;
};
SweepAcrossResult run_sweep_across(
    const std::vector<SweepRequest>& parts, const JobControl& job = {},
    const std::function<void(size_t part, int index, const SweepSetting&)>& on_setting = {});
void correlate_sweep_across(SweepAcrossResult& r);

// The axes of each kind from the --param specs: a scoped spec ("grid.lambda=...") goes to its
// kind (which must be one of `bases`), an unscoped one to every kind that uses the parameter (at
// least one must); at most two per kind. Errors name the spec and the kinds.
std::string resolve_sweep_kinds(const std::vector<AccelBuildParams>& bases,
                                const std::vector<SweepParam>& params,
                                std::vector<std::vector<SweepAxis>>& axes);

}  // namespace accelscope
