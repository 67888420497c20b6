#include "app/cli/sweep_report.h"

#include <algorithm>
#include <fstream>

#include "app/cli/cli_common.h"
#include "app/cli/cli_structure.h"
#include "core/accel/structure_kinds.h"

namespace accelscope {

namespace {

nlohmann::json optional_json(const std::optional<double>& x) {
    return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

nlohmann::json json_of(const SweepSetting& s, const std::vector<SweepAxis>& axes) {
    nlohmann::json j;
    nlohmann::json values = nlohmann::json::object();
    for (size_t a = 0; a < s.values.size() && a < axes.size(); ++a)
        values[axes[a].name] = s.values[a];
    j["params"] = values;
    if (!s.error.empty()) {
        j["error"] = s.error;
        return j;
    }
    const MeasuredCost& m = s.measured;
    j["sah_cost"] = s.sah_cost;
    j["epo"] = optional_json(s.epo);
    j["build_seconds"] = s.build_seconds;
    j["rays"] = m.rays;
    j["hits"] = m.hits;
    j["box_tests_per_ray"] = m.box_tests;
    j["prim_tests_per_ray"] = m.prim_tests;
    j["steps_per_ray"] = m.steps;
    j["leaves_per_ray"] = m.leaves;
    j["leaf_count_stddev"] = m.leaf_stddev;
    j["ns_per_ray"] = m.ns_per_ray();
    j["mrays_per_s"] = m.mrays_per_s();
    if (const std::optional<double> g = s.gpu_ns_per_ray()) {
        j["gpu_ns_per_ray"] = *g;
        j["gpu_mrays_per_s"] = *g > 0.0 ? 1e3 / *g : 0.0;
    }
    if (!s.gpu_error.empty()) j["gpu_error"] = s.gpu_error;
    return j;
}

nlohmann::json json_of(const SweepCorrelations& c, const char* measured) {
    const auto pair = [](const SweepCorrelation& x) {
        return nlohmann::json{{"pearson", optional_json(x.pearson)},
                              {"spearman", optional_json(x.spearman)}};
    };
    nlohmann::json j = {{"measured", measured},
                        {"sah", pair(c.sah)},
                        {"epo", pair(c.epo)},
                        {"combined", pair(c.combined)}};
    j["combined"]["w"] = c.combined_w;
    return j;
}

bool has_gpu(const std::vector<const SweepSetting*>& settings) {
    return std::any_of(settings.begin(), settings.end(),
                       [](const SweepSetting* s) { return s->gpu_seconds.has_value(); });
}

std::vector<const SweepSetting*> settings_of(const SweepResult& r) {
    std::vector<const SweepSetting*> all;
    for (const SweepSetting& s : r.settings) all.push_back(&s);
    return all;
}

const char* clock_name(SweepClock c) { return c == SweepClock::Gpu ? "gpu" : "cpu"; }

// One CSV row: the axis columns (`names`, empty where the kind lacks one), then the figures.
void csv_row(std::ofstream& f, const SweepSetting& s, const std::vector<SweepAxis>& axes,
             const std::vector<std::string>& names) {
    for (const std::string& n : names) {
        for (size_t a = 0; a < axes.size() && a < s.values.size(); ++a)
            if (axes[a].name == n) f << s.values[a];
        f << ",";
    }
    const MeasuredCost& m = s.measured;
    if (!s.error.empty()) {
        f << ",,,,,,,,,,,\"" << s.error << "\"\n";
        return;
    }
    const std::optional<double> g = s.gpu_ns_per_ray();
    f << s.sah_cost << "," << (s.epo ? std::to_string(*s.epo) : "") << "," << m.box_tests << ","
      << m.prim_tests << "," << m.steps << "," << m.leaves << "," << m.leaf_stddev << ","
      << m.ns_per_ray() << "," << m.mrays_per_s() << "," << (g ? std::to_string(*g) : "") << ","
      << s.build_seconds << ",\n";
}

constexpr const char* kCsvFigures =
    "sah_cost,epo,box_tests_per_ray,prim_tests_per_ray,steps_per_ray,leaves_per_ray,"
    "leaf_count_stddev,ns_per_ray,mrays_per_s,gpu_ns_per_ray,build_seconds,error\n";

}  // namespace

double sweep_speedup(const SweepResult& r) {
    if (!r.best) return 0.0;
    const std::optional<double> best = setting_ns_per_ray(r.settings[*r.best], r.ranked_by);
    const std::optional<double> def = setting_ns_per_ray(r.defaults, r.ranked_by);
    return best && def && *best > 0.0 ? *def / *best : 0.0;
}

double sweep_across_speedup(const SweepAcrossResult& r) {
    if (!r.best) return 0.0;
    const SweepResult& part = r.parts[r.best->first];
    const std::optional<double> best =
        setting_ns_per_ray(part.settings[r.best->second], part.ranked_by);
    std::optional<double> fastest;
    for (const SweepResult& p : r.parts)
        if (const std::optional<double> d = setting_ns_per_ray(p.defaults, p.ranked_by))
            fastest = fastest ? std::min(*fastest, *d) : *d;
    return best && fastest && *best > 0.0 ? *fastest / *best : 0.0;
}

nlohmann::json sweep_to_json(const SweepRequest& rq, const SweepResult& r, const std::string& scene,
                             const std::string& rays_kind) {
    const std::vector<SweepAxis>& axes = rq.axes;
    nlohmann::json j;
    j["scene"] = scene;
    j["structure"] = structure_name(rq.base.kind);
    j["traversal"] = traversal_name(rq.traversal);
    j["rays_kind"] = rays_kind;
    j["rays"] = rq.batch.rays.size();
    j["repeat"] = rq.repeat;
    j["threads_tracing"] = 1;
    j["ranked_by"] = clock_name(r.ranked_by);
    j["eval_cost"] = {{"kt", rq.eval_cost.kt}, {"ki", rq.eval_cost.ki}};
    j["base_params"] = accel_params_to_json(rq.base);
    nlohmann::json jaxes = nlohmann::json::array();
    for (const SweepAxis& a : axes) jaxes.push_back({{"name", a.name}, {"values", a.values}});
    j["axes"] = jaxes;
    j["defaults"] = json_of(r.defaults, axes);
    j["settings"] = nlohmann::json::array();
    for (const SweepSetting& s : r.settings) j["settings"].push_back(json_of(s, axes));
    j["correlations"] = json_of(r.cpu, "ns_per_ray");
    if (has_gpu(settings_of(r))) j["correlations_gpu"] = json_of(r.gpu, "gpu_ns_per_ray");
    if (r.best) {
        j["best"] = json_of(r.settings[*r.best], axes);
        j["best"]["index"] = *r.best;
        j["best"]["speedup_over_defaults"] = sweep_speedup(r);
    } else {
        j["best"] = nullptr;
    }
    return j;
}

nlohmann::json sweep_across_to_json(const std::vector<SweepRequest>& rqs,
                                    const SweepAcrossResult& r, const std::string& scene,
                                    const std::string& rays_kind) {
    nlohmann::json j;
    j["scene"] = scene;
    j["rays_kind"] = rays_kind;
    j["kinds"] = nlohmann::json::array();
    std::vector<const SweepSetting*> all;
    for (size_t p = 0; p < r.parts.size() && p < rqs.size(); ++p) {
        j["kinds"].push_back(sweep_to_json(rqs[p], r.parts[p], scene, rays_kind));
        for (const SweepSetting& s : r.parts[p].settings) all.push_back(&s);
    }
    j["correlations"] = json_of(r.pooled_cpu, "ns_per_ray");
    if (has_gpu(all)) j["correlations_gpu"] = json_of(r.pooled_gpu, "gpu_ns_per_ray");
    if (r.best) {
        const auto [p, i] = *r.best;
        j["best"] = json_of(r.parts[p].settings[i], rqs[p].axes);
        j["best"]["structure"] = structure_name(rqs[p].base.kind);
        j["best"]["traversal"] = traversal_name(rqs[p].traversal);
        j["best"]["kind_index"] = p;
        j["best"]["index"] = i;
        j["best"]["speedup_over_defaults"] = sweep_speedup(r.parts[p]);
        j["best"]["speedup_over_fastest_defaults"] = sweep_across_speedup(r);
    } else {
        j["best"] = nullptr;
    }
    return j;
}

std::string write_sweep_csv(const std::string& path, const SweepResult& r,
                            const std::vector<SweepAxis>& axes) {
    std::ofstream f(path);
    if (!f) return path + ": cannot write";
    std::vector<std::string> names;
    for (const SweepAxis& a : axes) {
        names.push_back(a.name);
        f << a.name << ",";
    }
    f << kCsvFigures;
    for (const SweepSetting& s : r.settings) csv_row(f, s, axes, names);
    f.flush();
    return f ? "" : path + ": cannot write";
}

std::string write_sweep_across_csv(const std::string& path, const std::vector<SweepRequest>& rqs,
                                   const SweepAcrossResult& r) {
    std::ofstream f(path);
    if (!f) return path + ": cannot write";
    std::vector<std::string> names;  // every kind's axes, once each
    for (const SweepRequest& rq : rqs)
        for (const SweepAxis& a : rq.axes)
            if (std::find(names.begin(), names.end(), a.name) == names.end())
                names.push_back(a.name);
    f << "structure,traversal,";
    for (const std::string& n : names) f << n << ",";
    f << kCsvFigures;
    for (size_t p = 0; p < r.parts.size() && p < rqs.size(); ++p)
        for (const SweepSetting& s : r.parts[p].settings) {
            f << structure_name(rqs[p].base.kind) << "," << traversal_name(rqs[p].traversal) << ",";
            csv_row(f, s, rqs[p].axes, names);
        }
    f.flush();
    return f ? "" : path + ": cannot write";
}

std::string write_sweep_files(const std::string& json_path, const std::string& csv_path,
                              const std::vector<SweepRequest>& rqs, const SweepAcrossResult& r,
                              const std::string& scene) {
    if (rqs.empty() || r.parts.empty()) return "nothing to write";
    const std::string rays = ray_distribution_name(rqs[0].batch.distribution);
    const bool across = rqs.size() > 1;
    if (!json_path.empty()) {
        const nlohmann::json j = across ? sweep_across_to_json(rqs, r, scene, rays)
                                        : sweep_to_json(rqs[0], r.parts[0], scene, rays);
        if (!write_json_file(json_path, j)) return json_path + ": cannot write";
    }
    if (!csv_path.empty()) {
        const std::string err = across ? write_sweep_across_csv(csv_path, rqs, r)
                                       : write_sweep_csv(csv_path, r.parts[0], rqs[0].axes);
        if (!err.empty()) return err;
    }
    return {};
}

}  // namespace accelscope
