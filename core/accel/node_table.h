#pragma once
// What the tree view, the node inspector, the box overlay and picking read of a built structure
// of any kind: one NodeTable per structure, made by its kind's adapter (structure_adapter.h).
// Node ids are the structure's own (a grid: cell indices).
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/geometry/aabb.h"
#include "core/geometry/ray.h"

namespace accelscope {

struct AccelBuildParams;

// One box the overlay draws: a BVH node's box, a kd-tree split plane or leaf voxel, a grid cell.
struct OverlayNode {
    glm::vec3 bmin{0.0f}, bmax{0.0f};
    uint32_t id = 0;  // the structure's node id (grid: cell index); increasing along the table
    uint32_t depth = 0;
    // Table indices of up to 8 children (a wide BVH's), unused ones kInvalidId; none: a leaf.
    std::array<uint32_t, 8> child = no_children();
    uint32_t prims = 0;  // primitives (kd: references) in the subtree; grid: the cell's references
    double sah = 0.0;    // the node's term of the structure's cost (docs/algorithms.md section 1)

    bool is_leaf() const { return child[0] == kInvalidId; }
    static constexpr std::array<uint32_t, 8> no_children() {
        std::array<uint32_t, 8> c{};
        c.fill(kInvalidId);
        return c;
    }
    void set_children(uint32_t a, uint32_t b) {
        child[0] = a;
        child[1] = b;
    }
};

struct NodeChildren {
    std::array<uint32_t, 8> id{};
    uint32_t count = 0;
};

// The node inspector's view of one node, in the order it is shown.
struct NodeDetails {
    struct Line {
        std::string text;
        std::string tooltip;
    };
    struct Link {
        const char* name;  // "parent", "left" ...
        uint32_t node;     // kInvalidId: none (shown disabled)
    };
    // A bit field of the node as laid out in memory: word, bit range, bits, meaning.
    struct BitField {
        std::string name;
        uint32_t word = 0, hi = 0, lo = 0;
        std::string bits, meaning;
    };
    std::string title;        // "node 5: inner, depth 3"
    std::vector<Line> lines;  // box, surface area, contents, cost term, measures
    uint32_t prim_count = 0;  // a leaf's (or cell's) primitives: the count and the first ids
    std::vector<uint32_t> prims;
    bool has_prims = false;
    std::vector<Link> links;
    std::vector<std::string> notes;  // greyed ("a grid has no hierarchy")
    // Memory: the node's bytes at their offset, notes on the rows, the decoded fields.
    std::string memory_title;
    std::vector<uint8_t> bytes;
    size_t offset = 0;
    std::vector<std::string> memory_notes;
    std::vector<Line> memory_lines;
    std::vector<BitField> fields;
};

class NodeTable {
  public:
    virtual ~NodeTable() = default;

    // Ids 0..size()-1 can be selected.
    virtual size_t size() const = 0;
    virtual const char* node_word() const { return "node"; }  // "node", "cell": in messages
    // false: no hierarchy (a grid); the tree view lists listed() instead.
    virtual bool hierarchical() const { return true; }
    virtual std::span<const uint32_t> listed() const { return {}; }
    virtual std::string list_caption() const { return {}; }  // the flat list's heading
    // What the overlay's boxes are, when not simply node boxes; what OverlayNode::prims counts.
    virtual const char* overlay_note() const { return nullptr; }
    virtual const char* count_word() const { return "primitives"; }
    virtual uint32_t root() const { return 0; }
    virtual NodeChildren children(uint32_t n) const = 0;
    virtual uint32_t parent(uint32_t n) const = 0;
    virtual uint32_t depth(uint32_t n) const = 0;
    virtual Aabb box(uint32_t n) const = 0;  // what framing the selection fits
    // The box a traversal event's node id stands for (the stepper draws it): box(n), or a
    // kind's special ids (a grid's whole box); nullopt for none.
    virtual std::optional<Aabb> event_box(uint32_t n) const {
        return has(n) ? std::optional<Aabb>(box(n)) : std::nullopt;
    }
    // An inner node's split plane clipped to its box (a kd-tree's), drawn by the stepper.
    virtual std::optional<Aabb> split_plane(uint32_t) const { return std::nullopt; }
    virtual std::string row_label(uint32_t n) const = 0;
    // `settings`: what the inspector marks (the BHH13 measure selected).
    virtual NodeDetails details(uint32_t n, const AccelBuildParams& settings,
                                size_t max_prims) const = 0;
    // The "selected ..." line of a run's report.
    virtual std::string report_line(uint32_t n) const = 0;
    // The node a primary-ray hit selects (a BVH: the leaf holding the triangle; a kd-tree: the
    // leaf containing the hit point; a grid: its cell); kInvalidId when none.
    virtual uint32_t pick(const Ray& ray, const Hit& hit) const = 0;

    // The boxes the overlay draws, and whether they are always coloured by primitive count (a
    // grid's cells have no depths to colour by).
    const std::vector<OverlayNode>& overlay() const { return overlay_; }
    bool overlay_by_count() const { return overlay_by_count_; }
    bool has(uint32_t n) const { return n < size(); }

  protected:
    std::vector<OverlayNode> overlay_;
    bool overlay_by_count_ = false;
};

}  // namespace accelscope
