#pragma once
// The boxes of a structure's node table (core/accel/overlay_nodes.h: BVH node boxes, kd-tree split
// planes and leaf voxels, grid cells) as wire cubes, one instance per box, all drawn with ONE
// instanced draw call (24 line vertices made in the vertex shader), depth-tested against the mesh.
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/accel/node_table.h"
#include "core/bvh/bvh.h"
#include "core/cost/sah_cost.h"
#include "core/render/image.h"
#include "render/box_batch.h"

namespace accelscope {

// What a box's colour shows when colouring by value (BoxSelection::color_by_depth on).
enum class BoxColorMode : uint8_t {
    Depth,      // node depth, viridis over the selected depth range
    SahCost,    // the node's term of the SAH cost (sah_contribution), log-scaled viridis
    PrimCount,  // primitives in the node's subtree (a leaf: its own), log-scaled viridis
    // Measured by the Cost lab (set_measured): the node's EPO term (Aila et al. 2013) and how
    // often the lab's ray batch entered it; log-scaled viridis. 0 until measured.
    EpoShare,
    Visits,
    // gpu-sah's task pool (set_build_phase): 1 for a node one workgroup built in one step, 2 for
    // one split in chunks by many workgroups (VBHH13's large phases).
    BuildPhase,
};
const char* box_color_mode_name(BoxColorMode mode);

// Which boxes are drawn: a depth range, or only the leaves within it, coloured by depth through
// the viridis map over the selected range, by a value, or in one colour.
struct BoxSelection {
    uint32_t depth_min = 0;  // root = depth 0
    uint32_t depth_max = 6;  // inclusive
    bool leaves_only = false;
    bool color_by_depth = true;  // colour by `mode`'s value; false: one colour
    BoxColorMode mode = BoxColorMode::Depth;
    glm::vec3 color{1.0f, 0.55f, 0.1f};  // when not colouring by depth
    bool hide_unlit =
        false;  // with a highlighted node: boxes outside its subtree hidden, not dimmed
    // Colouring by a value: only boxes whose value lies in [value_min, value_max] are drawn (the
    // Boxes panel's range filter, as the Radeon Raytracing Analyzer filters by its counters).
    double value_min = 0.0, value_max = INFINITY;
    friend bool operator==(const BoxSelection&, const BoxSelection&) = default;
};

// The colour of a box at `depth` under the selection (what the legend shows).
Rgba8 box_color(const BoxSelection& selection, uint32_t depth);

// The value range of the boxes a selection draws, for the SahCost and PrimCount modes' log-scaled
// colour map (what the legend shows); lo <= hi, both > 0 when there are boxes.
struct BoxValueRange {
    double lo = 1.0, hi = 1.0;
};
// The colour of a value under a log-scaled map over `range`.
Rgba8 box_value_color(double value, const BoxValueRange& range);

class BoxOverlay {
  public:
    BoxOverlay() = default;
    BoxOverlay(const BoxOverlay&) = delete;
    BoxOverlay& operator=(const BoxOverlay&) = delete;

    std::string init();
    // Takes the boxes and depths of a new tree (copied: the overlay does not keep the Bvh) and
    // re-applies the current selection.
    // `cost` gives the SahCost mode's per-node terms (sah_contribution).
    void set_tree(const Bvh& bvh, const SahCost& cost = {});
    // Takes any structure's node table. `forced_mode`: every entry is drawn, coloured by this
    // value whatever the selection says (the grid's cells: by reference count).
    void set_nodes(std::vector<OverlayNode> nodes, std::optional<BoxColorMode> forced_mode = {});
    // The Cost lab's per-node measures of the current structure, by node id (EPO terms, visits;
    // shorter vectors or NaN: unknown, drawn as 0). A new structure (set_nodes) clears them.
    void set_measured(const std::vector<double>& epo_by_id,
                      const std::vector<double>& visits_by_id);
    // The phase that built each node, by node id (GpuPoolLog::node_phase); cleared like the
    // measures.
    void set_build_phase(const std::vector<uint8_t>& phase_by_id);
    bool has_measured(BoxColorMode mode) const;
    // Counts of the boxes in the selected depth range by value (log-spaced bins over the
    // positive values, the zeros in bin 0), before the range filter; the range is written.
    std::vector<float> value_histogram(BoxColorMode mode, int bins, BoxValueRange& range) const;
    // Rebuilds the instance buffer when the selection changed.
    void select(const BoxSelection& selection);
    // Highlights the subtree of the node with id `node`: its boxes keep their colours (the node
    // itself is drawn white), every other box is dimmed (hidden with BoxSelection::hide_unlit).
    // kInvalidId (the default), or an id not in the table, highlights nothing.
    void highlight(uint32_t node);
    // At most max_instances boxes: the shallowest first (instances are ordered by depth).
    void draw(const glm::mat4& view_projection, size_t max_instances = ~size_t(0)) const;

    const BoxSelection& selection() const { return selection_; }
    size_t instance_count() const { return instances_; }
    // Counts instance uploads: a cached image of the boxes is stale once it changes.
    uint64_t generation() const { return generation_; }
    uint32_t tree_depth() const { return tree_depth_; }  // deepest node; 0 for an empty tree
    uint32_t highlighted() const { return highlight_; }
    // The SahCost / PrimCount value range of the drawn boxes (the legend's ends).
    const BoxValueRange& value_range() const { return range_; }
    // The colour each node gets under the current selection (before highlighting), by table index;
    // nodes the selection does not draw have alpha 0. Computed on the CPU once per tree/selection.
    const std::vector<Rgba8>& node_colors() const { return colors_; }
    // The value of table entry `n` under `mode` (depth, SAH term, primitive count).
    double node_value(uint32_t n, BoxColorMode mode) const;
    const std::vector<OverlayNode>& nodes() const { return nodes_; }
    const std::optional<BoxColorMode>& forced_mode() const { return forced_mode_; }

  private:
    void upload_instances();
    uint32_t index_of(uint32_t id) const;  // table index of a node id; kInvalidId: not in it

    BoxBatch batch_;
    std::vector<OverlayNode> nodes_;
    std::vector<double> epo_, visits_, phase_;  // by table index (empty: not measured)
    std::optional<BoxColorMode> forced_mode_;
    BoxSelection selection_;
    std::vector<Rgba8> colors_;
    BoxValueRange range_;
    size_t instances_ = 0;
    uint64_t generation_ = 0;
    uint32_t tree_depth_ = 0;
    uint32_t highlight_ = kInvalidId;  // node id
};

}  // namespace accelscope
