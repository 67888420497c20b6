#include "core/accel/accel_build.h"

#include <cstdio>

#include "core/accel/structure_kinds.h"
#include "core/bvh/build/builders.h"
#include "core/bvh/build/gpu_bvh_backend.h"
#include "core/exec/memory_budget.h"

namespace accelscope {

SahCost cost_of(const AccelBuildParams& p) { return adapter_of(p.kind).cost(p); }

std::string validate(const AccelBuildParams& p) {
    const StructureAdapter& a = adapter_of(p.kind);
    if (std::string err = validate_params(a.param_sections(), a.settings(p)); !err.empty())
        return err;
    if (built_by_bvh_builder(p.kind) && builder_row(tree_builder(p.bvh)).gpu)
        return gpu_builder_problem(tree_builder(p.bvh));  // no GPU, or no backend linked
    return {};
}

bool same_params(const AccelBuildParams& a, const AccelBuildParams& b, bool used_only) {
    if (a.kind != b.kind) return false;
    const StructureAdapter& ad = adapter_of(a.kind);
    return same_params(ad.param_sections(), ad.settings(a), ad.settings(b), used_only);
}

std::string check_build_memory(size_t triangles, const AccelBuildParams& p) {
    const StructureAdapter& a = adapter_of(p.kind);
    std::string what = "building the ";
    what.append(a.title(p)).append(" over ").append(std::to_string(triangles)).append(" triangles");
    if (built_by_bvh_builder(p.kind) && builder_row(tree_builder(p.bvh)).gpu)
        if (std::string err = gpu_builder_problem(tree_builder(p.bvh), triangles); !err.empty())
            return err;  // the GPU's own limit first
    return check_memory(what, a.build_bytes(triangles, p));
}

Accel build_accel(const Scene& scene, const AccelBuildParams& p, const JobControl& job) {
    return adapter_of(p.kind).build(scene, p, job);
}

AccelStats compute_accel_stats(const Accel& a, const SahCost& cost) {
    if (a.empty()) {
        AccelStats s;
        s.kind = a.kind();
        return s;
    }
    return adapter_of(a.kind()).stats(a, cost);
}

}  // namespace accelscope
