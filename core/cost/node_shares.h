#pragma once
// Predicted against measured cost node by node (the cost lab, issue 17; docs/algorithms.md
// section 1.1). A node's predicted term is its SAH term C_n SA(n)/SA(root) (the node table's
// `sah`), optionally mixed with its EPO term; its measured term is C_n visits(n) / rays, the same
// per-visit cost times how often the batch entered it (C_n = K_T inner, K_I |n| leaf; a grid
// cell: K_T + K_I refs). Each term over its sum is the node's share; the measured share over the
// predicted one is how much more often the rays came than the SAH's area probability says.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/accel/node_table.h"
#include "core/cost/sah_cost.h"

namespace accelscope {

struct NodeShare {
    uint32_t id = 0;
    bool leaf = false;
    uint32_t visits = 0;
    double sah = 0.0;       // predicted share (SAH)
    double epo = 0.0;       // predicted share (EPO; 0 without EPO terms)
    double measured = 0.0;  // measured share
};

struct NodeShares {
    std::vector<NodeShare> nodes;  // the node table's overlay order
    bool has_epo = false;
    // Over the nodes: each predictor's share against the measured share.
    std::optional<double> sah_pearson, sah_spearman, epo_pearson, epo_spearman;
    double measured_cost = 0.0;   // sum of the measured terms (the SAH's counterpart per ray)
    double predicted_cost = 0.0;  // sum of the SAH terms (the tree's SAH cost)
};

// `visits` and `epo` by node id (empty epo: none); `rays`: the batch's size. Nodes the overlay
// does not list (a grid's empty cells) are left out.
NodeShares node_shares(const NodeTable& table, const std::vector<double>& visits,
                       const std::vector<double>& epo, size_t rays, const SahCost& cost);

// The nodes most worth a look, for plots that cannot draw millions: `limit` of them, half inner
// nodes and half leaves (where both have that many), each the largest by predicted or measured
// share (indices into shares.nodes, largest first).
std::vector<size_t> top_node_shares(const NodeShares& shares, size_t limit);

}  // namespace accelscope
