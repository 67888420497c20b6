#include "core/cost/correlation.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace accelscope {

namespace {

std::vector<double> ranks(std::span<const double> v) {
    std::vector<size_t> order(v.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for (size_t i = 0; i < order.size();) {
        size_t j = i;
        while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
        const double mean = 0.5 * double(i + j) + 1.0;  // ranks from 1, ties share their mean
        for (size_t k = i; k <= j; ++k) r[order[k]] = mean;
        i = j + 1;
    }
    return r;
}

// A constant side has no correlation. Equal up to rounding counts as constant: the same tree
// summed in another order (a BVH4 whose leaves hold their triangles in another order) differs in
// the last bits, and a correlation with that noise would be arbitrary.
bool constant(std::span<const double> v) {
    if (v.empty()) return true;
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return *hi - *lo <= 1e-12 * std::max(std::abs(*hi), std::abs(*lo));
}

}  // namespace

std::optional<double> pearson(std::span<const double> x, std::span<const double> y) {
    const size_t n = std::min(x.size(), y.size());
    if (n < 2) return std::nullopt;
    if (constant(x.first(n)) || constant(y.first(n))) return std::nullopt;
    double mx = 0.0, my = 0.0;
    for (size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
    mx /= double(n);
    my /= double(n);
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (size_t i = 0; i < n; ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    if (sxx <= 0.0 || syy <= 0.0) return std::nullopt;
    return sxy / std::sqrt(sxx * syy);
}

std::optional<double> spearman(std::span<const double> x, std::span<const double> y) {
    const size_t n = std::min(x.size(), y.size());
    if (n < 2 || constant(x.first(n)) || constant(y.first(n))) return std::nullopt;
    const std::vector<double> rx = ranks(x.first(n)), ry = ranks(y.first(n));
    return pearson(rx, ry);
}

}  // namespace accelscope
