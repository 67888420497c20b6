#include "core/hybrid/calibrate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/bvh/build/build.h"
#include "core/grid/grid_build.h"
#include "core/hybrid/sample_rays.h"
#include "core/hybrid/trace_batch.h"

namespace accelscope {

namespace {

// Solves the m x m normal equations (X^T X) beta = X^T y by Gauss-Jordan with partial pivoting;
// false when a pivot is tiny relative to the matrix (singular / collinear regressors).
bool least_squares(const std::vector<std::array<double, 3>>& x, const std::vector<double>& y, int m,
                   double beta[3]) {
    double a[3][4] = {};
    double scale = 0.0;
    for (size_t i = 0; i < x.size(); ++i)
        for (int r = 0; r < m; ++r) {
            for (int c = 0; c < m; ++c) a[r][c] += x[i][r] * x[i][c];
            a[r][m] += x[i][r] * y[i];
        }
    for (int r = 0; r < m; ++r) scale = std::max(scale, std::abs(a[r][r]));
    for (int col = 0; col < m; ++col) {
        int piv = col;
        for (int r = col + 1; r < m; ++r)
            if (std::abs(a[r][col]) > std::abs(a[piv][col])) piv = r;
        if (!(std::abs(a[piv][col]) > 1e-10 * scale)) return false;
        for (int c = 0; c <= m; ++c) std::swap(a[col][c], a[piv][c]);
        for (int r = 0; r < m; ++r) {
            if (r == col) continue;
            const double f = a[r][col] / a[col][col];
            for (int c = col; c <= m; ++c) a[r][c] -= f * a[col][c];
        }
    }
    for (int r = 0; r < m; ++r) beta[r] = a[r][m] / a[r][r];
    return true;
}

double geometric_mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += std::log(x);
    return std::exp(s / double(v.size()));
}

}  // namespace

CalibrationSample measure_scene(const Scene& scene, const std::string& name,
                                const HybridParams& params, const JobControl& job) {
    CalibrationSample s;
    s.scene = name;
    s.triangles = scene.size();
    if (scene.size() == 0 || job.stopped()) return s;
    Grid grid;
    s.grid_build_s =
        time_build_best([&] { grid = build_grid(scene, params.grid); }, params.repeats);
    s.grid_res = grid.res;
    s.grid_refs = grid.refs.size();
    job.report(0.2);
    if (job.stopped()) return s;
    Bvh bvh;
    s.hier_build_s =
        time_build_best([&] { bvh = build_bvh(scene, params.hierarchy); }, params.repeats);
    job.report(0.6);
    if (job.stopped()) return s;
    const std::vector<Ray> rays =
        hybrid_sample_rays(scene.bounds, params.ray_kind, params.sample_rays, params.seed);
    s.rays = uint32_t(rays.size());
    std::vector<Hit> grid_hits, bvh_hits;
    GridBatchTracer tracer(grid, scene);
    s.grid_ray_s =
        time_best([&] { tracer.trace(rays, grid_hits); }, params.repeats) / double(rays.size());
    job.report(0.8);
    s.hier_ray_s = time_best([&] { trace_bvh_batch(bvh, scene, rays, bvh_hits); }, params.repeats) /
                   double(rays.size());
    for (size_t i = 0; i < rays.size(); ++i)
        s.mismatches += grid_hits[i].prim != bvh_hits[i].prim || grid_hits[i].t != bvh_hits[i].t;
    job.report(1.0);
    return s;
}

RayCostModel fit_ray_model(std::span<const CalibrationSample> samples, double* rms) {
    RayCostModel m;
    const size_t n = samples.size();
    std::vector<std::array<double, 3>> x(n);
    std::vector<double> y(n);
    for (size_t i = 0; i < n; ++i) {
        x[i] = {1.0, std::log(samples[i].grid_ray_s),
                std::log(double(std::max<uint64_t>(1, samples[i].triangles)))};
        y[i] = std::log(samples[i].hier_ray_s);
    }
    int terms = n >= 4 ? 3 : (n >= 2 ? 2 : 1);
    double beta[3] = {0.0, 1.0, 0.0};
    for (; terms >= 2; --terms)
        if (least_squares(x, y, terms, beta)) break;
    if (terms <= 1) {
        // a only, b = 1: log(hier / grid) averaged.
        terms = 1;
        double s = 0.0;
        for (size_t i = 0; i < n; ++i) s += y[i] - x[i][1];
        beta[0] = n ? s / double(n) : 0.0;
        beta[1] = 1.0;
        beta[2] = 0.0;
    } else if (terms == 2) {
        beta[2] = 0.0;
    }
    m.a = beta[0];
    m.b = beta[1];
    m.c = beta[2];
    m.terms = uint32_t(terms);
    if (rms) {
        double ss = 0.0;
        for (size_t i = 0; i < n; ++i) {
            const double r = y[i] - (m.a + m.b * x[i][1] + m.c * x[i][2]);
            ss += r * r;
        }
        *rms = n ? std::sqrt(ss / double(n)) : 0.0;
    }
    return m;
}

HybridConstants fit_constants(std::span<const CalibrationSample> samples,
                              const HybridParams& params, uint32_t threads, std::string source) {
    HybridConstants k;
    std::vector<double> grid_rate, hier_rate;
    for (const CalibrationSample& s : samples) {
        grid_rate.push_back(s.grid_build_s / double(std::max<uint64_t>(1, s.triangles)));
        hier_rate.push_back(s.hier_build_s / std::max(1.0, n_log2_n(s.triangles)));
    }
    if (!samples.empty()) {
        k.grid_build_per_triangle = geometric_mean(grid_rate);
        k.hier_build_cb = geometric_mean(hier_rate);
        k.ray_model = fit_ray_model(samples, &k.rms_log_residual);
    }
    k.ray_kind = params.ray_kind;
    k.sample_rays = params.sample_rays;
    k.lambda = params.grid.lambda;
    k.threads = threads;
    k.scenes = uint32_t(samples.size());
    k.source = std::move(source);
    return k;
}

}  // namespace accelscope
