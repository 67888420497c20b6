#include "render/box_overlay.h"

#include <algorithm>
#include <cmath>

#include "core/bvh/bvh_adapter.h"
#include "core/render/color_map.h"
#include "render/gl.h"

namespace accelscope {

namespace {

constexpr Rgba8 kHighlightColor{255, 255, 255, 255};  // the selected node's own box
constexpr float kDim = 0.3f;  // colour scale outside the highlighted subtree

}  // namespace

Rgba8 box_color(const BoxSelection& s, uint32_t depth) {
    if (!s.color_by_depth) {
        const glm::vec3 c = glm::clamp(s.color, 0.0f, 1.0f) * 255.0f + 0.5f;
        return Rgba8{uint8_t(c.r), uint8_t(c.g), uint8_t(c.b), 255};
    }
    // The map spans the selected range, so the shown depths use all of it.
    const float span = float(std::max(1u, s.depth_max - std::min(s.depth_min, s.depth_max)));
    return viridis((float(depth) - float(s.depth_min)) / span);
}

const char* box_color_mode_name(BoxColorMode mode) {
    switch (mode) {
        case BoxColorMode::Depth:
            return "depth";
        case BoxColorMode::SahCost:
            return "SAH cost";
        case BoxColorMode::PrimCount:
            return "primitives";
        case BoxColorMode::EpoShare:
            return "EPO term";
        case BoxColorMode::Visits:
            return "measured visits";
        case BoxColorMode::BuildPhase:
            return "build phase (gpu-sah)";
    }
    return "?";
}

Rgba8 box_value_color(double value, const BoxValueRange& r) {
    const double lo = std::max(r.lo, 1e-30), hi = std::max(r.hi, lo);
    const double v = std::clamp(value, lo, hi);
    const double span = std::log(hi) - std::log(lo);
    return viridis(span > 0.0 ? float((std::log(v) - std::log(lo)) / span) : 0.5f);
}

double BoxOverlay::node_value(uint32_t n, BoxColorMode mode) const {
    if (n >= nodes_.size()) return 0.0;
    switch (mode) {
        case BoxColorMode::Depth:
            return nodes_[n].depth;
        case BoxColorMode::SahCost:
            return nodes_[n].sah;
        case BoxColorMode::PrimCount:
            return nodes_[n].prims;
        case BoxColorMode::EpoShare:
            return n < epo_.size() && std::isfinite(epo_[n]) ? epo_[n] : 0.0;
        case BoxColorMode::Visits:
            return n < visits_.size() && std::isfinite(visits_[n]) ? visits_[n] : 0.0;
        case BoxColorMode::BuildPhase:
            return n < phase_.size() && std::isfinite(phase_[n]) ? phase_[n] : 0.0;
    }
    return 0.0;
}

void BoxOverlay::set_measured(const std::vector<double>& epo_by_id,
                              const std::vector<double>& visits_by_id) {
    const auto by_index = [&](const std::vector<double>& by_id) {
        std::vector<double> v;
        if (by_id.empty()) return v;
        v.assign(nodes_.size(), NAN);
        for (uint32_t i = 0; i < nodes_.size(); ++i)
            if (nodes_[i].id < by_id.size()) v[i] = by_id[nodes_[i].id];
        return v;
    };
    epo_ = by_index(epo_by_id);
    visits_ = by_index(visits_by_id);
    upload_instances();
}

void BoxOverlay::set_build_phase(const std::vector<uint8_t>& phase_by_id) {
    phase_.clear();
    if (!phase_by_id.empty()) {
        phase_.assign(nodes_.size(), NAN);
        for (uint32_t i = 0; i < nodes_.size(); ++i)
            if (nodes_[i].id < phase_by_id.size())
                phase_[i] = 1.0 + double(phase_by_id[nodes_[i].id]);
    }
    upload_instances();
}

bool BoxOverlay::has_measured(BoxColorMode mode) const {
    if (mode == BoxColorMode::BuildPhase) return !phase_.empty();
    if (mode == BoxColorMode::EpoShare) return !epo_.empty();
    if (mode == BoxColorMode::Visits) return !visits_.empty();
    return true;
}

std::vector<float> BoxOverlay::value_histogram(BoxColorMode mode, int bins,
                                               BoxValueRange& range) const {
    std::vector<float> h(size_t(std::max(bins, 2)), 0.0f);
    double lo = INFINITY, hi = 0.0;
    const auto in_depth = [&](const OverlayNode& n) {
        return forced_mode_ ||
               (n.depth >= selection_.depth_min && n.depth <= selection_.depth_max &&
                !(selection_.leaves_only && !n.is_leaf()));
    };
    for (uint32_t i = 0; i < nodes_.size(); ++i) {
        if (!in_depth(nodes_[i])) continue;
        const double v = node_value(i, mode);
        if (v > 0.0) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    range = hi > 0.0 ? BoxValueRange{lo, hi} : BoxValueRange{};
    const double span = hi > lo ? std::log(hi) - std::log(lo) : 0.0;
    for (uint32_t i = 0; i < nodes_.size(); ++i) {
        if (!in_depth(nodes_[i])) continue;
        const double v = node_value(i, mode);
        size_t b = 0;
        if (v > 0.0 && span > 0.0)
            b = std::min(h.size() - 1,
                         1 + size_t((std::log(v) - std::log(lo)) / span * double(h.size() - 2)));
        else if (v > 0.0)
            b = 1;
        h[b] += 1.0f;
    }
    return h;
}

std::string BoxOverlay::init() { return batch_.init(); }

void BoxOverlay::set_tree(const Bvh& bvh, const SahCost& cost) {
    // The BVH adapter's node table (core/bvh/bvh_adapter.h) makes the entries.
    set_nodes(bvh_adapter().node_table(Accel::borrow(bvh), 0, cost)->overlay());
}

void BoxOverlay::set_nodes(std::vector<OverlayNode> nodes,
                           std::optional<BoxColorMode> forced_mode) {
    nodes_ = std::move(nodes);
    epo_.clear();
    visits_.clear();
    phase_.clear();
    forced_mode_ = forced_mode;
    tree_depth_ = 0;
    highlight_ = kInvalidId;  // node ids of the previous structure mean nothing in this one
    for (const OverlayNode& n : nodes_) tree_depth_ = std::max(tree_depth_, n.depth);
    upload_instances();
}

uint32_t BoxOverlay::index_of(uint32_t id) const {
    // Ids increase along the table (overlay_nodes.h); BVH and kd-tree tables have id = index.
    if (id < nodes_.size() && nodes_[id].id == id) return id;
    const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), id,
                                     [](const OverlayNode& n, uint32_t v) { return n.id < v; });
    return it != nodes_.end() && it->id == id ? uint32_t(it - nodes_.begin()) : kInvalidId;
}

void BoxOverlay::select(const BoxSelection& selection) {
    if (selection == selection_) return;
    selection_ = selection;
    upload_instances();
}

void BoxOverlay::highlight(uint32_t node) {
    if (index_of(node) == kInvalidId) node = kInvalidId;
    if (node == highlight_) return;
    highlight_ = node;
    upload_instances();
}

void BoxOverlay::upload_instances() {
    // With a highlighted node: 1 for the boxes of its subtree, found by walking the child links.
    const uint32_t highlighted = index_of(highlight_);
    std::vector<uint8_t> lit;
    if (highlighted != kInvalidId) {
        lit.assign(nodes_.size(), 0);
        std::vector<uint32_t> stack{highlighted};
        while (!stack.empty()) {
            const uint32_t n = stack.back();
            stack.pop_back();
            lit[n] = 1;
            for (uint32_t c : nodes_[n].child)
                if (c != kInvalidId) stack.push_back(c);
        }
    }
    const auto in_depth = [&](const OverlayNode& n) {
        if (forced_mode_) return true;  // a grid's cells: no depths or inner nodes to select by
        if (n.depth < selection_.depth_min || n.depth > selection_.depth_max) return false;
        return !(selection_.leaves_only && !n.is_leaf());
    };
    // The value modes' range over the boxes of the depth range (positive values only: the map
    // is logarithmic); the range filter then keeps those inside [value_min, value_max].
    const BoxColorMode mode = forced_mode_.value_or(selection_.mode);
    const bool by_value = forced_mode_ ? *forced_mode_ != BoxColorMode::Depth
                                       : selection_.color_by_depth && mode != BoxColorMode::Depth;
    const bool filtered = by_value && !forced_mode_ &&
                          (selection_.value_min > 0.0 || std::isfinite(selection_.value_max));
    const auto drawn = [&](const OverlayNode& n) {
        if (!in_depth(n)) return false;
        if (!filtered) return true;
        const double v = node_value(uint32_t(&n - nodes_.data()), mode);
        return v >= selection_.value_min && v <= selection_.value_max;
    };
    range_ = BoxValueRange{};
    if (by_value) {
        double lo = INFINITY, hi = 0.0;
        for (uint32_t i = 0; i < nodes_.size(); ++i) {
            if (!in_depth(nodes_[i])) continue;
            const double v = node_value(i, mode);
            if (v > 0.0) lo = std::min(lo, v), hi = std::max(hi, v);
        }
        if (hi > 0.0) range_ = BoxValueRange{lo, hi};
    }
    colors_.assign(nodes_.size(), Rgba8{0, 0, 0, 0});
    // Shallow boxes first, so a prefix of the instances is a coarser view of the same selection
    // (what a moving camera draws, see draw()).
    std::vector<uint32_t> order;
    for (uint32_t i = 0; i < nodes_.size(); ++i)
        if (drawn(nodes_[i])) order.push_back(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return nodes_[a].depth < nodes_[b].depth; });
    std::vector<BoxInstance> boxes;
    for (const uint32_t i : order) {
        const OverlayNode& n = nodes_[i];
        Rgba8 c = by_value ? box_value_color(node_value(i, mode), range_)
                           : box_color(selection_, n.depth);
        colors_[i] = c;
        if (i == highlighted) {
            c = kHighlightColor;
        } else if (!lit.empty() && !lit[i]) {
            if (selection_.hide_unlit) continue;
            c = Rgba8{uint8_t(c.r * kDim), uint8_t(c.g * kDim), uint8_t(c.b * kDim), 255};
        }
        boxes.push_back(BoxInstance{n.bmin, n.bmax, c});
    }
    instances_ = boxes.size();
    ++generation_;
    batch_.upload(boxes);
}

void BoxOverlay::draw(const glm::mat4& view_projection, size_t max_instances) const {
    batch_.draw(view_projection, true, max_instances);
}

}  // namespace accelscope
