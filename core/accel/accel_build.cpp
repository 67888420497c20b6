#include "core/accel/accel_build.h"

#include "core/bvh/build/build.h"
#include "core/grid/grid_build.h"
#include "core/kdtree/kd_build.h"

namespace accelscope {

SahCost AccelBuildParams::cost() const {
    return kind == StructureKind::Kdtree ? kd.cost : bvh.cost;
}

std::string validate(const AccelBuildParams& p) {
    switch (p.kind) {
        case StructureKind::Bvh:
            return validate(p.bvh);
        case StructureKind::Kdtree:
            return validate(p.kd);
        case StructureKind::Grid:
            return validate(p.grid);
    }
    return "unknown structure";
}

Accel build_accel(const Scene& scene, const AccelBuildParams& p, const JobControl& job) {
    Accel a;
    a.kind = p.kind;
    switch (p.kind) {
        case StructureKind::Bvh:
            a.bvh = std::make_shared<const Bvh>(build_bvh(scene, p.bvh, job));
            break;
        case StructureKind::Kdtree:
            a.kd = std::make_shared<const KdTree>(build_kdtree(scene, p.kd, job));
            break;
        case StructureKind::Grid:
            a.grid = std::make_shared<const Grid>(build_grid(scene, p.grid, job));
            break;
    }
    return a;
}

AccelStats accel_stats_of(const BvhStats& b) {
    return AccelStats{b.nodes, b.leaves, b.depth_max, b.sah_cost, b.memory_bytes, b, {}, {}};
}

AccelStats accel_stats_of(const KdStats& k) {
    return AccelStats{k.nodes, k.leaves, k.depth_max, k.sah_cost, k.memory_bytes, {}, k, {}};
}

AccelStats accel_stats_of(const GridStats& g) {
    return AccelStats{g.cells, g.nonempty_cells, 0, g.cost, g.memory_bytes, {}, {}, g};
}

AccelStats compute_accel_stats(const Accel& a, const SahCost& cost) {
    switch (a.kind) {
        case StructureKind::Bvh:
            return accel_stats_of(compute_stats(*a.bvh, cost));
        case StructureKind::Kdtree:
            return accel_stats_of(compute_kd_stats(*a.kd, cost));
        case StructureKind::Grid:
            return accel_stats_of(compute_grid_stats(*a.grid, cost));
    }
    return {};
}

}  // namespace accelscope
