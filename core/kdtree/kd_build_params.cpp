#include "core/kdtree/kd_build_params.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace accelscope {

std::string validate(const KdBuildParams& p) {
    std::ostringstream err;
    err.precision(10);
    auto check_range = [&](const char* name, double v, double lo, double hi, bool hi_open = false) {
        const bool ok = v >= lo && (hi_open ? v < hi : v <= hi);
        if (err.tellp() == 0 && !ok)
            err << name << " = " << v << " is outside the valid range [" << lo << ", " << hi
                << (hi_open ? ")" : "]");
    };
    check_range("kt", p.cost.kt, 0.0, 1e6);
    check_range("ki", p.cost.ki, 1e-6, 1e6);
    check_range("empty-bonus", p.empty_bonus, 0.0, 1.0, true);
    if (p.max_depth != 0) check_range("max-depth", p.max_depth, 1, KdBuildParams::kMaxDepth);
    check_range("min-leaf", p.min_leaf, 1, KdBuildParams::kMaxMinLeaf);
    if (err.tellp() != 0 && std::string(err.str()).rfind("max-depth", 0) == 0)
        err << " (or 0 for automatic)";
    return err.str();
}

uint32_t effective_max_depth(const KdBuildParams& p, size_t n) {
    if (p.max_depth != 0) return std::min(p.max_depth, KdBuildParams::kMaxDepth);
    const double d = 8.0 + 1.3 * std::log2(double(std::max<size_t>(n, 1)));
    return std::clamp<uint32_t>(uint32_t(d), 1u, KdBuildParams::kMaxDepth);
}

}  // namespace accelscope
