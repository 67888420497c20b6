#include "core/cost/node_shares.h"

#include <algorithm>
#include <cmath>

#include "core/cost/correlation.h"

namespace accelscope {

NodeShares node_shares(const NodeTable& table, const std::vector<double>& visits,
                       const std::vector<double>& epo, size_t rays, const SahCost& cost) {
    NodeShares r;
    r.has_epo = !epo.empty();
    double sum_sah = 0.0, sum_epo = 0.0, sum_measured = 0.0;
    const double kt = cost.kt, ki = cost.ki;
    for (const OverlayNode& o : table.overlay()) {
        NodeShare s;
        s.id = o.id;
        s.leaf = o.is_leaf();
        s.visits = o.id < visits.size() ? uint32_t(visits[o.id]) : 0;
        const double per_visit =
            table.hierarchical() ? (s.leaf ? ki * o.prims : kt) : kt + ki * o.prims;
        s.sah = std::isfinite(o.sah) ? o.sah : 0.0;
        s.epo = o.id < epo.size() && std::isfinite(epo[o.id]) ? epo[o.id] : 0.0;
        s.measured = rays ? per_visit * s.visits / double(rays) : 0.0;
        sum_sah += s.sah;
        sum_epo += s.epo;
        sum_measured += s.measured;
        r.nodes.push_back(s);
    }
    r.predicted_cost = sum_sah;
    r.measured_cost = sum_measured;
    std::vector<double> sah, ep, measured;
    sah.reserve(r.nodes.size());
    ep.reserve(r.nodes.size());
    measured.reserve(r.nodes.size());
    for (NodeShare& s : r.nodes) {
        s.sah = sum_sah > 0.0 ? s.sah / sum_sah : 0.0;
        s.epo = sum_epo > 0.0 ? s.epo / sum_epo : 0.0;
        s.measured = sum_measured > 0.0 ? s.measured / sum_measured : 0.0;
        sah.push_back(s.sah);
        ep.push_back(s.epo);
        measured.push_back(s.measured);
    }
    r.sah_pearson = pearson(sah, measured);
    r.sah_spearman = spearman(sah, measured);
    if (r.has_epo) {
        r.epo_pearson = pearson(ep, measured);
        r.epo_spearman = spearman(ep, measured);
    }
    return r;
}

std::vector<size_t> top_node_shares(const NodeShares& shares, size_t limit) {
    // Inner nodes and leaves apart: the few inner nodes near the root hold the largest shares,
    // and a tree's leaves would otherwise not be drawn at all.
    const auto key = [&](size_t i) {
        return std::max(shares.nodes[i].sah, shares.nodes[i].measured);
    };
    const auto by_key = [&](size_t a, size_t b) { return key(a) > key(b); };
    std::vector<size_t> inner, leaves;
    for (size_t i = 0; i < shares.nodes.size(); ++i)
        (shares.nodes[i].leaf ? leaves : inner).push_back(i);
    const size_t half = limit / 2;
    const size_t take_inner =
        std::min(inner.size(), std::max(half, limit - std::min(leaves.size(), half)));
    const size_t take_leaves = std::min(leaves.size(), limit - take_inner);
    std::partial_sort(inner.begin(), inner.begin() + ptrdiff_t(take_inner), inner.end(), by_key);
    std::partial_sort(leaves.begin(), leaves.begin() + ptrdiff_t(take_leaves), leaves.end(),
                      by_key);
    inner.resize(take_inner);
    inner.insert(inner.end(), leaves.begin(), leaves.begin() + ptrdiff_t(take_leaves));
    std::sort(inner.begin(), inner.end(), by_key);
    return inner;
}

}  // namespace accelscope
