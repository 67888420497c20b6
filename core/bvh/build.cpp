#include "core/bvh/build.h"

#include "core/bvh/build_binned_sah.h"
#include "core/bvh/build_median.h"
#include "core/bvh/build_sweep_sah.h"

namespace accelscope {

Bvh build_bvh(const Scene& scene, const BvhBuildParams& params, const JobControl& job) {
    const BuildPrims prims = make_build_prims(scene);
    switch (params.builder) {
        case BvhBuilder::MedianSpatial: return build_median_spatial(prims, params, job);
        case BvhBuilder::MedianObject: return build_median_object(prims, params, job);
        case BvhBuilder::SweepSah: return build_sweep_sah(prims, params, job);
        case BvhBuilder::BinnedSah: return build_binned_sah(prims, params, job);
    }
    return {};
}

}  // namespace accelscope
