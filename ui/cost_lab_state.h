#pragma once
// What the Cost lab panel (ui/cost_lab_panel.cpp) edits and shows (issue 17; docs/algorithms.md
// section 1.1): the ray batch it measures with, the active structure's predicted (SAH, EPO) and
// measured cost with their history, and a sweep of one or two parameters with its settings as
// they finish. The app (app/explorer/cost_lab_controller.h) runs the work in the background and
// fills the results in.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/cost/measured_cost.h"
#include "core/cost/node_shares.h"
#include "core/cost/sweep.h"

namespace accelscope {

// One measurement of a built structure.
struct CostLabEntry {
    std::string structure;  // its name in the structure list ("BVH binned-sah #2")
    std::string settings;   // what distinguishes it ("kt 1.5, max-leaf 4")
    std::string traversal;
    double sah = 0.0;           // with the evaluation constants
    std::optional<double> epo;  // BVH kinds
    MeasuredCost measured;
    std::optional<double> gpu_ns_per_ray;  // timed on the GPU tracer too (CostLabState::gpu_time)
    std::string gpu_error;                 // why it was not
    uint64_t id = 0;                       // counts the lab's measurements
    uint32_t serial = 0;                   // the structure's (BuiltStructure::serial)
    // Per node, by the structure's node ids: the EPO terms (empty: not a BVH) and the batch's
    // visits (the Boxes panel colours by them).
    std::vector<double> node_epo, node_visits;
    // Predicted against measured shares node by node (the newest entry only; older entries drop
    // them to save memory).
    NodeShares shares;
};

struct CostLabSweepAxis {
    std::string name;  // a numeric row of the kind's parameter table ("" : none)
    double lo = 1.0, hi = 4.0;
    int steps = 5;
    bool log = false;
};

struct CostLabState {
    // The batch: the view's camera, this many rays (primary image of about that size).
    RayDistribution rays = RayDistribution::Primary;
    int batch_rays = 1 << 16;
    int repeat = 5;
    bool auto_measure = true;  // measure every new active structure (auto-rebuild's too)
    float eval_kt = 1.0f, eval_ki = 1.0f;  // SAH and EPO of every entry use these
    float epo_weight = 0.5f;               // w of (1 - w) SAH + w EPO
    // Time the batch on the GPU tracer too (on the UI thread, which holds the GL context: the
    // view pauses while it runs); sweeps then rank by `rank_by`.
    bool gpu_time = false;
    SweepClock rank_by = SweepClock::Cpu;
    int node_points = 2000;   // nodes drawn in the shares plot (those of the largest shares)
    bool nodes_open = false;  // the node shares section open in the first frame
    bool nodes_mix_epo = false;  // the node shares' predictor: SAH, or (1 - w) SAH + w EPO

    // Set by the app.
    bool measuring = false;
    double measure_progress = 0.0;
    std::vector<CostLabEntry> history;  // oldest first, at most kHistory
    std::string error;

    // The sweep: one axis, or two (axis[1].name not empty), over the next build's kind or, across
    // kinds, over every kind in `kinds` (each built with the axes it uses, its defaults if none).
    CostLabSweepAxis axis[2] = {{"kt", 0.5, 4.0, 8, false}, {"", 1.0, 16.0, 4, false}};
    bool across_kinds = false;
    std::vector<StructureKind> kinds;
    bool sweep_running = false;
    double sweep_progress = 0.0;
    std::vector<SweepRequest> sweep_requests;  // of the result below: one per kind swept
    SweepAcrossResult sweep;                   // filled setting by setting while running
    std::string sweep_error;
    bool plot_log_y = false;                       // the sweep plot's y axes on a log scale
    std::string export_base = "accelscope-sweep";  // Export writes BASE.json and BASE.csv
    std::string export_message;

    static constexpr size_t kHistory = 12;
    static constexpr int kMinRays = 1024, kMaxRays = 1 << 20;
};

}  // namespace accelscope
