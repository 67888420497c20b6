#include "core/grid/grid_build_params.h"

#include <sstream>

namespace accelscope {

std::string validate(const GridBuildParams& p) {
    std::ostringstream err;
    err.precision(10);
    if (!(p.lambda > 0.0f && p.lambda <= GridBuildParams::kMaxLambda))
        err << "lambda = " << p.lambda << " is outside the valid range (0, "
            << GridBuildParams::kMaxLambda << "]";
    else if (p.max_resolution < 1 || p.max_resolution > GridBuildParams::kMaxResolution)
        err << "max-resolution = " << p.max_resolution << " is outside the valid range [1, "
            << GridBuildParams::kMaxResolution << "]";
    return err.str();
}

}  // namespace accelscope
