#include "core/cost/sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "core/accel/structure_kinds.h"
#include "core/cost/correlation.h"
#include "core/cost/cost_tree.h"
#include "core/cost/epo.h"
#include "core/text_format.h"

namespace accelscope {

namespace {

bool numeric(const ParamRow& r) {
    return r.type == ParamType::Float || r.type == ParamType::Double || r.type == ParamType::U32 ||
           r.type == ParamType::U64;
}

bool integral(const ParamRow& r) { return r.type == ParamType::U32 || r.type == ParamType::U64; }

bool in_range(const ParamRow& r, double v) {
    if (r.zero_means && v == 0.0) return true;
    const bool above = r.lo_open ? v > r.lo : v >= r.lo;
    const bool below = r.hi_key ? true : (r.hi_open ? v < r.hi : v <= r.hi);
    return above && below;
}

SweepSetting measure_setting(const SweepRequest& rq, const AccelBuildParams& params,
                             const JobControl& job) {
    SweepSetting s;
    s.params = params;
    if (std::string err = validate(params); !err.empty()) {
        s.error = std::move(err);
        return s;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const Accel accel = build_accel(*rq.scene, params, job);
    s.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (job.stopped()) return s;
    s.sah_cost = compute_accel_stats(accel, rq.eval_cost).cost;
    if (rq.epo) s.epo = accel_epo(accel, *rq.scene, rq.eval_cost, job);
    s.measured = measure_cost(accel, rq.traversal, *rq.scene, rq.batch, rq.repeat);
    if (rq.gpu && !job.stopped()) {
        double seconds = 0.0;
        s.gpu_error = rq.gpu(accel, rq.batch, seconds);
        if (s.gpu_error.empty()) s.gpu_seconds = seconds;
    }
    return s;
}

// A spec's kind prefix: "grid.lambda" names the grid's lambda; a name without a known kind
// before its first dot is a plain name.
void split_kind(SweepParam& p) {
    const size_t dot = p.name.find('.');
    if (dot == std::string::npos || !parse_structure(p.name.substr(0, dot))) return;
    p.kind = p.name.substr(0, dot);
    p.name = p.name.substr(dot + 1);
}

}  // namespace

std::optional<SweepParam> parse_sweep_param(std::string_view spec, std::string& error) {
    const auto fail = [&] {
        error = "--param " + std::string(spec) +
                ": expected NAME=LO:HI:STEPS or NAME=LO:HI:STEPS:log (STEPS 1..64)";
        return std::nullopt;
    };
    const size_t eq = spec.find('=');
    if (eq == std::string_view::npos || eq == 0) return fail();
    SweepParam p;
    p.name = std::string(spec.substr(0, eq));
    std::vector<std::string> parts;
    std::string rest(spec.substr(eq + 1));
    for (size_t at = 0;;) {
        const size_t colon = rest.find(':', at);
        parts.push_back(rest.substr(at, colon == std::string::npos ? colon : colon - at));
        if (colon == std::string::npos) break;
        at = colon + 1;
    }
    if (parts.size() == 4 && parts[3] == "log") {
        p.log = true;
        parts.pop_back();
    }
    if (parts.size() != 3) return fail();
    char* end = nullptr;
    p.lo = std::strtod(parts[0].c_str(), &end);
    if (parts[0].empty() || *end) return fail();
    p.hi = std::strtod(parts[1].c_str(), &end);
    if (parts[1].empty() || *end) return fail();
    const long steps = std::strtol(parts[2].c_str(), &end, 10);
    if (parts[2].empty() || *end || steps < 1 || steps > 64) return fail();
    p.steps = uint32_t(steps);
    split_kind(p);
    return p;  // the range itself is resolve_sweep_axis's to check
}

std::string sweep_param_names(StructureKind kind) {
    std::string names;
    for (const ParamSection& s : adapter_of(kind).param_sections())
        for (const ParamRow& r : s.rows) {
            const std::string n = param_name(r);
            if (!numeric(r) || (", " + names + ", ").find(", " + n + ", ") != std::string::npos)
                continue;  // a name in two sections (the BHH13 and BHH15 seeds) once
            names += (names.empty() ? "" : ", ") + n;
        }
    return names;
}

std::vector<std::string> sweep_params_used(const AccelBuildParams& base) {
    std::vector<std::string> names;
    const StructureAdapter& a = adapter_of(base.kind);
    const void* outer = a.settings(base);
    for (const ParamSection& s : a.param_sections()) {
        if (!section_used(s, outer)) continue;
        for (const ParamRow& r : s.rows)
            if (numeric(r) && param_used(r, section_owner(s, outer)) &&
                std::find(names.begin(), names.end(), param_name(r)) == names.end())
                names.emplace_back(param_name(r));
    }
    return names;
}

std::string resolve_sweep_axis(const AccelBuildParams& base, const SweepParam& p, SweepAxis& out) {
    out = SweepAxis{};
    out.name = p.name;
    if (!std::isfinite(p.lo) || !std::isfinite(p.hi) || p.lo > p.hi)
        return "--param " + p.name + ": LO must not exceed HI";
    if (p.log && !(p.lo > 0.0)) return "--param " + p.name + ": a log scale needs LO > 0";
    if (p.steps < 1 || p.steps > 64) return "--param " + p.name + ": STEPS must be in 1..64";
    const StructureKind kind = base.kind;
    const void* outer = adapter_of(kind).settings(base);
    bool unused = false;
    for (const ParamSection& s : adapter_of(kind).param_sections())
        for (const ParamRow& r : s.rows) {
            if (!numeric(r) || (p.name != param_name(r) && p.name != r.key)) continue;
            if (!section_used(s, outer) || !param_used(r, section_owner(s, outer))) {
                unused = true;
                continue;
            }
            out.row = &r;
            out.section = &s;
        }
    if (!out.row && unused)
        return "--param " + p.name + ": not used by these " + structure_name(kind) +
               " settings (another builder or option uses it)";
    if (!out.row)
        return "--param " + p.name + ": " + structure_name(kind) + " has no such parameter (" +
               sweep_param_names(kind) + ")";
    for (uint32_t i = 0; i < p.steps; ++i) {
        const double f = p.steps == 1 ? 0.0 : double(i) / double(p.steps - 1);
        double v = p.log ? p.lo * std::pow(p.hi / p.lo, f) : p.lo + (p.hi - p.lo) * f;
        if (integral(*out.row)) v = std::round(v);
        if (!out.values.empty() && out.values.back() == v) continue;
        if (!in_range(*out.row, v))
            return "--param " + p.name + ": " + format_text("%g", v) +
                   " is outside the valid range " + param_range_text(*out.row, out.section->rows);
        out.values.push_back(v);
    }
    return {};
}

std::optional<double> SweepSetting::gpu_ns_per_ray() const {
    if (!gpu_seconds || measured.rays == 0) return std::nullopt;
    return *gpu_seconds * 1e9 / double(measured.rays);
}

std::optional<double> setting_ns_per_ray(const SweepSetting& s, SweepClock clock) {
    if (!s.error.empty()) return std::nullopt;
    if (clock == SweepClock::Gpu) return s.gpu_ns_per_ray();
    return s.measured.rays ? std::optional<double>(s.measured.ns_per_ray()) : std::nullopt;
}

SweepCorrelations correlate_settings(const std::vector<const SweepSetting*>& settings,
                                     SweepClock clock) {
    SweepCorrelations r;
    std::vector<double> sah, epo, time;
    bool all_epo = true;
    for (const SweepSetting* s : settings) {
        const std::optional<double> ns = setting_ns_per_ray(*s, clock);
        if (!ns) continue;
        sah.push_back(s->sah_cost);
        time.push_back(*ns);
        all_epo = all_epo && s->epo.has_value();
        epo.push_back(s->epo.value_or(0.0));
    }
    r.sah = {pearson(sah, time), spearman(sah, time)};
    if (!all_epo || sah.empty()) return r;
    r.epo = {pearson(epo, time), spearman(epo, time)};
    std::vector<double> mix(sah.size());
    double best = -2.0;
    for (int k = 0; k <= 100; ++k) {
        const double w = k / 100.0;
        for (size_t i = 0; i < sah.size(); ++i) mix[i] = (1.0 - w) * sah[i] + w * epo[i];
        const std::optional<double> p = pearson(mix, time);
        if (p && *p > best) {
            best = *p;
            r.combined_w = w;
            r.combined = {p, spearman(mix, time)};
        }
    }
    return r;
}

void correlate_sweep(SweepResult& r) {
    std::vector<const SweepSetting*> all;
    r.best.reset();
    for (size_t i = 0; i < r.settings.size(); ++i) {
        all.push_back(&r.settings[i]);
        const std::optional<double> ns = setting_ns_per_ray(r.settings[i], r.ranked_by);
        if (ns && (!r.best || *ns < *setting_ns_per_ray(r.settings[*r.best], r.ranked_by)))
            r.best = i;
    }
    r.cpu = correlate_settings(all, SweepClock::Cpu);
    r.gpu = correlate_settings(all, SweepClock::Gpu);
}

SweepResult run_sweep(const SweepRequest& rq, const JobControl& job,
                      const std::function<void(int, const SweepSetting&)>& on_setting) {
    SweepResult r;
    r.ranked_by = rq.gpu ? rq.rank_by : SweepClock::Cpu;
    if (rq.axes.empty()) {  // a kind of a sweep across kinds without a parameter of its own
        r.defaults = measure_setting(rq, rq.base, job);
        if (job.stopped()) return r;
        r.settings.push_back(r.defaults);
        if (on_setting) on_setting(0, r.settings.back());
        correlate_sweep(r);
        return r;
    }
    // Every combination, the first axis slowest.
    std::vector<std::vector<double>> combos = {{}};
    for (const SweepAxis& a : rq.axes) {
        std::vector<std::vector<double>> next;
        for (const std::vector<double>& c : combos)
            for (double v : a.values) {
                next.push_back(c);
                next.back().push_back(v);
            }
        combos = std::move(next);
    }
    const double total = double(combos.size() + 2);
    r.defaults = measure_setting(rq, rq.base, job);
    if (on_setting) on_setting(-1, r.defaults);
    job.report(1.0 / total);
    for (size_t i = 0; i < combos.size() && !job.stopped(); ++i) {
        AccelBuildParams p = rq.base;
        void* outer = adapter_of(p.kind).settings(p);
        for (size_t a = 0; a < rq.axes.size(); ++a)
            set_param_value(*rq.axes[a].row, section_owner(*rq.axes[a].section, outer),
                            combos[i][a]);
        SweepSetting s = measure_setting(rq, p, job);
        s.values = combos[i];
        if (job.stopped()) break;
        r.settings.push_back(std::move(s));
        if (on_setting) on_setting(int(i), r.settings.back());
        job.report(double(i + 2) / total);
    }
    // The defaults once more at the end, the faster time kept: the first measurement of a
    // process runs colder (measured: up to 10% slower than the same setting later).
    if (!job.stopped() && r.defaults.error.empty()) {
        const SweepSetting again = measure_setting(rq, rq.base, job);
        if (!job.stopped() && again.measured.seconds < r.defaults.measured.seconds)
            r.defaults.measured = again.measured;
        if (!job.stopped() && again.gpu_seconds &&
            (!r.defaults.gpu_seconds || *again.gpu_seconds < *r.defaults.gpu_seconds))
            r.defaults.gpu_seconds = again.gpu_seconds;
    }
    correlate_sweep(r);
    return r;
}

void correlate_sweep_across(SweepAcrossResult& r) {
    std::vector<const SweepSetting*> all;
    r.best.reset();
    for (size_t p = 0; p < r.parts.size(); ++p) {
        const SweepResult& part = r.parts[p];
        for (const SweepSetting& s : part.settings) all.push_back(&s);
        if (!part.best) continue;
        const auto ns = [&](std::pair<size_t, size_t> at) {
            return *setting_ns_per_ray(r.parts[at.first].settings[at.second],
                                       r.parts[at.first].ranked_by);
        };
        if (!r.best || ns({p, *part.best}) < ns(*r.best)) r.best = {{p, *part.best}};
    }
    r.pooled_cpu = correlate_settings(all, SweepClock::Cpu);
    r.pooled_gpu = correlate_settings(all, SweepClock::Gpu);
}

SweepAcrossResult run_sweep_across(
    const std::vector<SweepRequest>& parts, const JobControl& job,
    const std::function<void(size_t, int, const SweepSetting&)>& on_setting) {
    SweepAcrossResult r;
    for (size_t p = 0; p < parts.size() && !job.stopped(); ++p) {
        JobControl part_job;
        part_job.stop = job.stop;
        part_job.progress = [&job, p, n = double(parts.size())](double f) {
            job.report((double(p) + f) / n);
        };
        r.parts.push_back(run_sweep(parts[p], part_job, [&](int index, const SweepSetting& s) {
            if (on_setting) on_setting(p, index, s);
        }));
    }
    correlate_sweep_across(r);
    return r;
}

std::string resolve_sweep_kinds(const std::vector<AccelBuildParams>& bases,
                                const std::vector<SweepParam>& params,
                                std::vector<std::vector<SweepAxis>>& axes) {
    axes.assign(bases.size(), {});
    std::string kinds;
    for (const AccelBuildParams& b : bases)
        kinds += (kinds.empty() ? "" : ", ") + std::string(structure_name(b.kind));
    for (const SweepParam& p : params) {
        const std::string spec = (p.kind.empty() ? "" : p.kind + ".") + p.name;
        bool placed = false;
        for (size_t k = 0; k < bases.size(); ++k) {
            const char* kind = structure_name(bases[k].kind);
            if (!p.kind.empty() && p.kind != kind) continue;
            const std::vector<std::string> used = sweep_params_used(bases[k]);
            // Unscoped: only the kinds that use it; scoped: its kind must (the error says why).
            if (p.kind.empty() && std::find(used.begin(), used.end(), p.name) == used.end())
                continue;
            SweepAxis axis;
            if (std::string err = resolve_sweep_axis(bases[k], p, axis); !err.empty())
                return p.kind.empty() ? err : "--param " + spec + err.substr(err.find(':'));
            if (axes[k].size() == 2)
                return "--param " + spec + ": " + kind + " has two swept parameters already";
            axes[k].push_back(std::move(axis));
            placed = true;
        }
        if (!placed && bases.size() == 1) {  // the kind's own message (no such name, unused)
            SweepAxis axis;
            return resolve_sweep_axis(bases[0], p, axis);
        }
        if (!placed)
            return "--param " + spec + ": " +
                   (p.kind.empty() ? "no kind of the sweep (" + kinds + ") uses it"
                                   : p.kind + " is not a kind of the sweep (" + kinds + ")");
    }
    return {};
}

}  // namespace accelscope
