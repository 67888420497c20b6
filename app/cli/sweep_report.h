#pragma once
// A sweep's report (core/cost/sweep.h) as `accelscope sweep` and the Cost lab panel write it:
// JSON with every setting, the defaults, the best and the correlations; CSV with a row per
// setting (README "sweep"). A sweep across kinds: one such object per kind under "kinds", the
// best over all and the pooled correlations; its CSV has a row per setting of every kind.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/cost/sweep.h"

namespace accelscope {

nlohmann::json sweep_to_json(const SweepRequest& request, const SweepResult& result,
                             const std::string& scene, const std::string& rays_kind);
nlohmann::json sweep_across_to_json(const std::vector<SweepRequest>& requests,
                                    const SweepAcrossResult& result, const std::string& scene,
                                    const std::string& rays_kind);

// The defaults' time per ray over the best setting's, by the result's clock (0 when either is
// missing).
double sweep_speedup(const SweepResult& result);
// The best setting of a sweep across kinds over the fastest kind's defaults (0: none).
double sweep_across_speedup(const SweepAcrossResult& result);

// "" when written, else "PATH: cannot write".
std::string write_sweep_csv(const std::string& path, const SweepResult& result,
                            const std::vector<SweepAxis>& axes);
std::string write_sweep_across_csv(const std::string& path, const std::vector<SweepRequest>& rqs,
                                   const SweepAcrossResult& result);

// The JSON and CSV of one request (a single kind's format) or several (across kinds), as the
// Cost lab exports them: "" when both were written, else the problem.
std::string write_sweep_files(const std::string& json_path, const std::string& csv_path,
                              const std::vector<SweepRequest>& requests,
                              const SweepAcrossResult& result, const std::string& scene);

}  // namespace accelscope
