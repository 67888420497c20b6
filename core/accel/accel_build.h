#pragma once
// Building any structure kind from one parameter set, and the statistics every kind reports
// (ALGORITHMS.md section 1: the SAH cost for the trees, the expected-cost figure for the grid),
// with the structure-specific figures beside them.
#include <optional>
#include <string>

#include "core/accel/accel.h"
#include "core/bvh/build/build_params.h"
#include "core/bvh/stats/bvh_stats.h"
#include "core/grid/grid_build_params.h"
#include "core/grid/grid_stats.h"
#include "core/job.h"
#include "core/kdtree/kd_build_params.h"
#include "core/kdtree/kd_stats.h"
#include "core/scene/scene.h"

namespace accelscope {

struct AccelBuildParams {
    StructureKind kind = StructureKind::Bvh;
    BvhBuildParams bvh;
    KdBuildParams kd;
    GridBuildParams grid;
    // The SAH constants of the kind built (the cost figure of its statistics).
    SahCost cost() const;
};

// Empty when valid; else the message of the kind's validate().
std::string validate(const AccelBuildParams& p);

// An empty structure of the kind when the scene is empty or the job was stopped.
Accel build_accel(const Scene& scene, const AccelBuildParams& params, const JobControl& job = {});

// What every kind reports (nodes = cells for the grid, leaves = non-empty cells), plus the kind's
// own statistics.
struct AccelStats {
    uint64_t nodes = 0, leaves = 0;
    uint32_t depth_max = 0;
    double cost = 0.0;  // SAH cost (trees), expected cost per ray (grid)
    uint64_t memory_bytes = 0;
    std::optional<BvhStats> bvh;
    std::optional<KdStats> kd;
    std::optional<GridStats> grid;
};
AccelStats compute_accel_stats(const Accel& a, const SahCost& cost);
// The common figures of one kind's statistics (what compute_accel_stats reports for it).
AccelStats accel_stats_of(const BvhStats& b);
AccelStats accel_stats_of(const KdStats& k);
AccelStats accel_stats_of(const GridStats& g);

}  // namespace accelscope
