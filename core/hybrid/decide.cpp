#include "core/hybrid/decide.h"

#include <algorithm>
#include <chrono>

#include "core/bvh/build/build.h"
#include "core/grid/grid_build.h"
#include "core/hybrid/sample_rays.h"
#include "core/hybrid/trace_batch.h"

namespace accelscope {

const char* choice_name(HybridChoice c) { return c == HybridChoice::Grid ? "grid" : "hierarchy"; }

BreakEven break_even(double build_grid, double ray_grid, double build_hier, double ray_hier) {
    BreakEven be;
    const double d_build = build_hier - build_grid;  // > 0: the grid starts ahead
    const double d_ray = ray_grid - ray_hier;        // > 0: the hierarchy gains per ray
    if (d_ray != 0.0) {
        const double r = d_build / d_ray;
        if (r > 0.0) {
            be.r_star = r;
            be.below = d_build > 0.0 ? HybridChoice::Grid : HybridChoice::Hierarchy;
            be.above = d_build > 0.0 ? HybridChoice::Hierarchy : HybridChoice::Grid;
            return be;
        }
    }
    // No crossing at R > 0: one line is never above the other for R >= 0. At R = 0 the builds
    // decide, and for R -> inf the per-ray costs; they agree here (or one of them ties).
    HybridChoice always;
    if (d_build > 0.0)
        always = HybridChoice::Grid;
    else if (d_build < 0.0)
        always = HybridChoice::Hierarchy;
    else
        always = d_ray > 0.0 ? HybridChoice::Hierarchy : HybridChoice::Grid;
    be.below = be.above = always;
    return be;
}

HybridChoice choose(double build_grid, double ray_grid, double build_hier, double ray_hier,
                    double rays) {
    return total_time(build_grid, ray_grid, rays) <= total_time(build_hier, ray_hier, rays)
               ? HybridChoice::Grid
               : HybridChoice::Hierarchy;
}

HybridDecision predict(const HybridConstants& k, uint64_t triangles, double grid_build_s,
                       double grid_ray_s, double rays) {
    HybridDecision d;
    d.triangles = triangles;
    d.grid_build_s = grid_build_s;
    d.grid_ray_s = grid_ray_s;
    d.hier_build_s = k.hier_build(triangles);
    d.hier_ray_s = k.ray_model.predict(grid_ray_s, triangles);
    d.rays = rays;
    d.total_grid_s = total_time(d.grid_build_s, d.grid_ray_s, rays);
    d.total_hier_s = total_time(d.hier_build_s, d.hier_ray_s, rays);
    d.break_even = break_even(d.grid_build_s, d.grid_ray_s, d.hier_build_s, d.hier_ray_s);
    d.choice = choose(d.grid_build_s, d.grid_ray_s, d.hier_build_s, d.hier_ray_s, rays);
    return d;
}

HybridRun decide(const Scene& scene, const HybridConstants& k, double rays,
                 const HybridParams& params, const JobControl& job) {
    HybridRun run;
    const auto t0 = std::chrono::steady_clock::now();
    const double build_s = time_once([&] { run.grid = build_grid(scene, params.grid, job); });
    const std::vector<Ray> sample =
        hybrid_sample_rays(scene.bounds, params.ray_kind, params.sample_rays, params.seed);
    GridBatchTracer tracer(run.grid, scene);
    std::vector<Hit> hits;
    const double ray_s = sample.empty()
                             ? 0.0
                             : time_best([&] { tracer.trace(sample, hits); }, params.repeats) /
                                   double(sample.size());
    run.decision = predict(k, scene.size(), build_s, ray_s, rays);
    run.decision.grid_res = run.grid.res;
    run.decision.sample_rays = uint32_t(sample.size());
    run.decision.decision_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return run;
}

HybridVerification verify(const Scene& scene, const HybridRun& run, const HybridParams& params,
                          const JobControl& job) {
    HybridVerification v;
    const HybridDecision& d = run.decision;
    Bvh bvh;
    v.hier_build_s =
        time_build_best([&] { bvh = build_bvh(scene, params.hierarchy, job); }, params.repeats);
    const double r = std::max(1.0, d.rays);
    const uint64_t n = uint64_t(std::min(r, double(params.verify_max_rays)));
    const std::vector<Ray> rays =
        hybrid_sample_rays(scene.bounds, params.ray_kind, size_t(n), params.seed + 1);
    v.rays_traced = rays.size();
    v.extrapolated = double(v.rays_traced) != d.rays;
    std::vector<Hit> grid_hits, bvh_hits;
    GridBatchTracer tracer(run.grid, scene);
    const double cnt = double(std::max<size_t>(1, rays.size()));
    v.grid_ray_s = time_best([&] { tracer.trace(rays, grid_hits); }, params.repeats) / cnt;
    v.hier_ray_s =
        time_best([&] { trace_bvh_batch(bvh, scene, rays, bvh_hits); }, params.repeats) / cnt;
    for (size_t i = 0; i < rays.size(); ++i)
        v.mismatches += grid_hits[i].prim != bvh_hits[i].prim || grid_hits[i].t != bvh_hits[i].t;
    v.total_grid_s = total_time(d.grid_build_s, v.grid_ray_s, d.rays);
    v.total_hier_s = total_time(v.hier_build_s, v.hier_ray_s, d.rays);
    v.break_even = break_even(d.grid_build_s, v.grid_ray_s, v.hier_build_s, v.hier_ray_s);
    v.best = choose(d.grid_build_s, v.grid_ray_s, v.hier_build_s, v.hier_ray_s, d.rays);
    v.choice_correct = v.best == d.choice;
    const double t_choice = d.choice == HybridChoice::Grid ? v.total_grid_s : v.total_hier_s;
    const double t_best = std::min(v.total_grid_s, v.total_hier_s);
    v.regret = t_best > 0.0 ? t_choice / t_best - 1.0 : 0.0;
    auto err = [](double pred, double meas) { return meas > 0.0 ? (pred - meas) / meas : 0.0; };
    v.err_hier_build = err(d.hier_build_s, v.hier_build_s);
    v.err_grid_ray = err(d.grid_ray_s, v.grid_ray_s);
    v.err_hier_ray = err(d.hier_ray_s, v.hier_ray_s);
    v.err_total_grid = err(d.total_grid_s, v.total_grid_s);
    v.err_total_hier = err(d.total_hier_s, v.total_hier_s);
    return v;
}

}  // namespace accelscope
