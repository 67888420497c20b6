#include "app/explorer/cost_lab_controller.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>

#include "app/cli/cli_common.h"
#include "app/cli/sweep_report.h"
#include "core/accel/structure_kinds.h"
#include "core/cost/epo.h"
#include "core/hybrid/sample_rays.h"
#include "core/text_format.h"
#include "render/gpu_batch_timing.h"

namespace accelscope {

namespace {

// The numeric settings a structure was built with, as "kt 1, max-leaf 4, bins 16".
std::string settings_text(const AccelBuildParams& p) {
    std::string text;
    const StructureAdapter& a = adapter_of(p.kind);
    const void* outer = a.settings(p);
    for (const ParamSection& s : a.param_sections()) {
        if (!section_used(s, outer)) continue;
        const void* owner = section_owner(s, outer);
        for (const ParamRow& r : s.rows) {
            if (r.type == ParamType::Bool || !param_used(r, owner)) continue;
            const std::string v = r.type == ParamType::Choice
                                      ? std::string(choice_name(r, owner))
                                      : format_text("%g", param_value(r, owner));
            text += (text.empty() ? "" : ", ") + std::string(param_name(r)) + " " + v;
        }
    }
    return text;
}

// The batch of the lab's settings for the view's camera (about batch_rays rays, 16:10).
RayBatch lab_batch(const Scene& scene, const Accel& reference, const CostLabState& s,
                   const Camera& camera) {
    uint32_t w = 0, h = 0;
    primary_image_size(uint64_t(s.batch_rays), w, h);
    return make_ray_batch(scene, reference, s.rays, camera, w, h);
}

void stop_thread(std::jthread& t) {
    if (t.joinable()) {
        t.request_stop();
        t.join();
    }
}

}  // namespace

CostLabController::~CostLabController() {
    stop();
    gpu_.reset();  // in the context it was made in (the UI thread's, still current)
}

void CostLabController::stop() {
    stop_thread(measure_);
    stop_thread(sweep_);
    measuring_ = sweeping_ = false;
}

std::string CostLabController::ask_gpu(const Accel& accel, const RayBatch& batch, Traversal t,
                                       uint32_t repeat, double& seconds,
                                       const std::stop_token& stop) {
    GpuAsk ask;
    ask.accel = &accel;
    ask.batch = &batch;
    ask.traversal = t;
    ask.repeat = repeat;
    std::unique_lock lock(gpu_mutex_);
    gpu_asks_.push_back(&ask);
    // The UI thread runs a taken ask to its end (it is not joining this job meanwhile: stop()
    // and update() run on it), so only an untaken one may be withdrawn.
    while (!ask.done) {
        if (stop.stop_requested() && !ask.taken) {
            gpu_asks_.erase(std::find(gpu_asks_.begin(), gpu_asks_.end(), &ask));
            return "stopped";
        }
        gpu_cv_.wait_for(lock, std::chrono::milliseconds(10));
    }
    seconds = ask.seconds;
    return ask.error;
}

void CostLabController::serve_gpu() {
    for (;;) {
        GpuAsk* ask = nullptr;
        {
            const std::lock_guard lock(gpu_mutex_);
            if (gpu_asks_.empty()) return;
            ask = gpu_asks_.front();
            gpu_asks_.pop_front();
            ask->taken = true;
        }
        std::string error;
        if (!gpu_ && gpu_unavailable_.empty()) {
            gpu_ = GpuTracer::create(error);
            if (!gpu_) gpu_unavailable_ = "no GPU tracer: " + error;
        }
        GpuBatchTime t;
        if (gpu_)
            error = time_gpu_batch(*gpu_, scene_, *ask->accel, ask->traversal, ask->batch->rays,
                                   ask->batch->any_hit, ask->repeat, t);
        {
            const std::lock_guard lock(gpu_mutex_);
            ask->error = gpu_ ? error : gpu_unavailable_;
            ask->seconds = t.seconds;
            ask->done = true;
        }
        gpu_cv_.notify_all();
    }
}

void CostLabController::start_measure(const CostLabState& state, const BuiltStructure& active,
                                      const Camera& camera) {
    stop_thread(measure_);
    measured_serial_ = active.serial;
    measuring_ = true;
    measure_progress_ = 0.0;
    CostLabEntry e;
    e.id = ++measurements_;
    e.serial = active.serial;
    e.structure = active.name;
    e.settings = settings_text(active.params);
    const Traversal t = default_traversal(active.kind());
    e.traversal = traversal_name(t);
    measure_ = std::jthread([this, e, t, accel = active.accel, state_copy = state,
                             camera](std::stop_token stop) mutable {
        JobControl job;
        job.stop = stop;
        job.progress = [this](double f) { measure_progress_ = 0.6 * f; };
        const SahCost eval{state_copy.eval_kt, state_copy.eval_ki};
        e.sah = compute_accel_stats(accel, eval).cost;
        if (std::optional<EpoResult> epo = accel_epo_nodes(accel, scene_, eval, job)) {
            e.epo = epo->total;
            e.node_epo = std::move(epo->node);
        }
        if (!stop.stop_requested()) {
            const RayBatch batch = lab_batch(scene_, accel, state_copy, camera);
            measure_progress_ = 0.7;
            e.measured = measure_cost(accel, t, scene_, batch, uint32_t(state_copy.repeat));
            measure_progress_ = 0.9;
            const std::shared_ptr<const NodeTable> table =
                adapter_of(accel.kind()).node_table(accel, 0, eval);
            const std::vector<uint32_t> v = node_visits(accel, t, scene_, batch, table->size());
            e.node_visits.assign(v.begin(), v.end());
            e.shares = node_shares(*table, e.node_visits, e.node_epo, batch.rays.size(), eval);
            if (state_copy.gpu_time && !batch.rays.empty()) {
                measure_progress_ = 0.95;
                double seconds = 0.0;
                e.gpu_error = ask_gpu(accel, batch, t, uint32_t(state_copy.repeat), seconds, stop);
                if (e.gpu_error.empty())
                    e.gpu_ns_per_ray = seconds * 1e9 / double(batch.rays.size());
            }
        }
        if (!stop.stop_requested()) {
            const std::lock_guard lock(mutex_);
            entry_ = std::move(e);
            if (entry_->measured.rays == 0)
                measure_error_ = "no rays: no primary ray of this camera hits the scene";
        }
        measuring_ = false;
    });
}

void CostLabController::start_sweep(CostLabState& state, const BuiltStructure* active,
                                    const AccelBuildParams& next, const Camera& camera) {
    stop_thread(sweep_);
    state.sweep_error.clear();
    state.export_message.clear();
    if (!active || active->empty()) {
        state.sweep_error = "build a structure first: its rays are the sweep's";
        return;
    }
    std::vector<SweepParam> params;
    for (const CostLabSweepAxis& a : state.axis)
        if (!a.name.empty())
            params.push_back({"", a.name, a.lo, a.hi, uint32_t(std::max(a.steps, 0)), a.log});
    if (params.empty()) {
        state.sweep_error = "choose a parameter to sweep";
        return;
    }
    std::vector<AccelBuildParams> bases;
    if (state.across_kinds) {
        for (StructureKind k : state.kinds) {
            bases.push_back(next);
            bases.back().kind = k;  // that kind's settings of the Structure panel
        }
        if (bases.empty()) {
            state.sweep_error = "choose the kinds to sweep across";
            return;
        }
    } else {
        bases.push_back(next);
    }
    std::vector<std::vector<SweepAxis>> axes;
    if (std::string e = resolve_sweep_kinds(bases, params, axes); !e.empty()) {
        state.sweep_error = e;
        return;
    }
    const RayBatch batch = lab_batch(scene_, active->accel, state, camera);
    if (batch.rays.empty()) {
        state.sweep_error = "no rays: no primary ray of this camera hits the scene";
        return;
    }
    std::vector<SweepRequest> rqs;
    for (size_t k = 0; k < bases.size(); ++k) {
        if (std::string e = validate(bases[k]); !e.empty()) {
            state.sweep_error = std::string(structure_name(bases[k].kind)) + ": " + e;
            return;
        }
        SweepRequest rq;
        rq.scene = &scene_;
        rq.base = bases[k];
        rq.traversal = default_traversal(bases[k].kind);
        rq.repeat = uint32_t(state.repeat);
        rq.eval_cost = {state.eval_kt, state.eval_ki};
        rq.axes = std::move(axes[k]);
        rq.batch = batch;
        rq.rank_by = state.gpu_time ? state.rank_by : SweepClock::Cpu;
        rqs.push_back(std::move(rq));
    }
    state.sweep_requests = rqs;
    state.sweep = SweepAcrossResult{};
    {
        const std::lock_guard lock(mutex_);
        partial_ = SweepAcrossResult{};
        ++sweep_version_;
    }
    sweeping_ = true;
    sweep_progress_ = 0.0;
    sweep_ = std::jthread([this, rqs, gpu = state.gpu_time](std::stop_token stop) mutable {
        // Timings of two jobs at once would measure each other: a measurement finishes first.
        while (measuring_ && !stop.stop_requested())
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        for (SweepRequest& rq : rqs)
            if (gpu)
                rq.gpu = [this, &stop, t = rq.traversal, repeat = rq.repeat](
                             const Accel& a, const RayBatch& b, double& seconds) {
                    return ask_gpu(a, b, t, repeat, seconds, stop);
                };
        JobControl job;
        job.stop = stop;
        job.progress = [this](double f) { sweep_progress_ = f; };
        SweepAcrossResult r =
            run_sweep_across(rqs, job, [&](size_t part, int index, const SweepSetting& s) {
                const std::lock_guard lock(mutex_);
                while (partial_.parts.size() <= part) {
                    partial_.parts.emplace_back();
                    partial_.parts.back().ranked_by = rqs[partial_.parts.size() - 1].rank_by;
                }
                SweepResult& p = partial_.parts[part];
                if (index < 0) {
                    p.defaults = s;
                } else {
                    p.settings.push_back(s);
                    correlate_sweep(p);
                    correlate_sweep_across(partial_);
                }
                ++sweep_version_;
            });
        {
            const std::lock_guard lock(mutex_);
            partial_ = std::move(r);
            ++sweep_version_;
        }
        sweeping_ = false;
    });
}

void CostLabController::update(CostLabState& state, const BuiltStructure* active,
                               const AccelBuildParams& next, const Camera& camera,
                               Commands& commands, MessageLog& log, bool wait) {
    const bool asked = commands.take_any(CommandKind::CostLabMeasure);
    // Not while a sweep times its settings (the new structure is measured after it).
    if (active && !active->empty() && !sweeping_ &&
        (asked || (state.auto_measure && active->serial != measured_serial_)))
        start_measure(state, *active, camera);
    if (commands.take_any(CommandKind::CostLabCancelSweep)) stop_thread(sweep_);
    if (commands.take_any(CommandKind::CostLabSweep)) {
        start_sweep(state, active, next, camera);
        if (!state.sweep_error.empty()) log.error("Cost lab sweep: " + state.sweep_error);
    }
    serve_gpu();
    if (wait) {  // the jobs' GPU timings run here meanwhile
        while (measuring_ || sweeping_) {
            serve_gpu();
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        if (measure_.joinable()) measure_.join();
        if (sweep_.joinable()) sweep_.join();
    }
    state.measuring = measuring_.load();
    state.measure_progress = measure_progress_.load();
    state.sweep_running = sweeping_.load();
    state.sweep_progress = sweep_progress_.load();
    {
        const std::lock_guard lock(mutex_);
        if (entry_) {
            if (!state.history.empty()) state.history.back().shares = NodeShares{};
            state.history.push_back(std::move(*entry_));
            if (state.history.size() > CostLabState::kHistory)
                state.history.erase(state.history.begin());
            entry_.reset();
        }
        state.error = measure_error_;
        if (shown_version_ != sweep_version_) {
            state.sweep = partial_;
            shown_version_ = sweep_version_;
        }
    }
    if (commands.take_any(CommandKind::CostLabExport)) {
        if (state.sweep_requests.empty() || state.sweep.parts.empty()) {
            state.export_message = "nothing to export: run a sweep first";
        } else {
            const std::string json = state.export_base + ".json", csv = state.export_base + ".csv";
            const std::string err =
                write_sweep_files(json, csv, state.sweep_requests, state.sweep, scene_.name);
            state.export_message =
                err.empty() ? "wrote " + json + " and " + csv : "export failed: " + err;
            (err.empty() ? log.info(state.export_message) : log.error(state.export_message));
        }
    }
}

void CostLabController::report(const CostLabState& state) const {
    for (const CostLabEntry& e : state.history) {
        std::printf(
            "cost lab   %s (%s): SAH %.3f, EPO %s, %.1f ns/ray, %.2f box / %.2f prim "
            "tests, %.2f steps, LCV %.2f per ray over %zu %s rays",
            e.structure.c_str(), e.traversal.c_str(), e.sah,
            e.epo ? format_text("%.3f", *e.epo).c_str() : "-", e.measured.ns_per_ray(),
            e.measured.box_tests, e.measured.prim_tests, e.measured.steps, e.measured.leaf_stddev,
            e.measured.rays, ray_distribution_name(state.rays));
        if (e.gpu_ns_per_ray) std::printf("; gpu %.1f ns/ray", *e.gpu_ns_per_ray);
        if (!e.gpu_error.empty()) std::printf("; gpu: %s", e.gpu_error.c_str());
        std::printf("\n");
    }
    if (!state.history.empty() && !state.history.back().shares.nodes.empty()) {
        const NodeShares& n = state.history.back().shares;
        const auto c = [](const std::optional<double>& v) {
            return v ? format_text("%.3f", *v) : std::string("-");
        };
        std::printf(
            "cost nodes %zu nodes: measured cost %.3f against SAH %.3f; share correlation SAH "
            "pearson %s spearman %s, EPO %s %s\n",
            n.nodes.size(), n.measured_cost, n.predicted_cost, c(n.sah_pearson).c_str(),
            c(n.sah_spearman).c_str(), c(n.epo_pearson).c_str(), c(n.epo_spearman).c_str());
    }
    const SweepAcrossResult& r = state.sweep;
    size_t settings = 0;
    for (const SweepResult& p : r.parts) settings += p.settings.size();
    if (settings > 0 && state.sweep_requests.size() == r.parts.size()) {
        std::printf("cost sweep %zu settings", settings);
        if (r.best) {
            const auto [p, i] = *r.best;
            const SweepRequest& rq = state.sweep_requests[p];
            const SweepSetting& b = r.parts[p].settings[i];
            std::printf(", best");
            if (r.parts.size() > 1) std::printf(" %s", structure_name(rq.base.kind));
            for (size_t a = 0; a < rq.axes.size(); ++a)
                std::printf(" %s = %g", rq.axes[a].name.c_str(), b.values[a]);
            std::printf(" at %.1f ns/ray (%.3fx the defaults)",
                        setting_ns_per_ray(b, r.parts[p].ranked_by).value_or(0.0),
                        sweep_speedup(r.parts[p]));
            if (b.gpu_ns_per_ray()) std::printf(", gpu %.1f ns/ray", *b.gpu_ns_per_ray());
        }
        const SweepCorrelations& c = r.parts.size() > 1 ? r.pooled_cpu : r.parts[0].cpu;
        std::printf("; SAH pearson %s\n",
                    c.sah.pearson ? format_text("%.3f", *c.sah.pearson).c_str() : "-");
    }
    if (!state.sweep_error.empty()) std::printf("cost sweep %s\n", state.sweep_error.c_str());
}

}  // namespace accelscope
