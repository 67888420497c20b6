#pragma once
// Lookups on the active structure of any kind (state.accel) that the panels and the app share:
// how many nodes (a grid: cells) can be selected, and the box of the selected one (a BVH node's
// box, a kd-tree node's voxel, a grid cell).
#include <cstddef>
#include <optional>

#include "ui/explorer_state.h"

namespace accelscope {

inline size_t selectable_count(const ExplorerState& s) {
    if (s.accel.empty()) return 0;
    switch (s.accel.kind) {
        case StructureKind::Bvh:
            return s.accel.bvh->nodes.size();
        case StructureKind::Kdtree:
            return s.accel.kd->nodes.size();
        case StructureKind::Grid:
            return size_t(s.accel.grid->cell_count());
    }
    return 0;
}

inline bool has_selection(const ExplorerState& s) { return s.selected_node < selectable_count(s); }

inline std::optional<Aabb> selected_box(const ExplorerState& s) {
    if (!has_selection(s)) return std::nullopt;
    const uint32_t n = s.selected_node;
    switch (s.accel.kind) {
        case StructureKind::Bvh:
            return s.accel.bvh->nodes[n].box();
        case StructureKind::Kdtree:
            if (s.kd_index && n < s.kd_index->voxels.size()) return s.kd_index->voxels[n];
            break;
        case StructureKind::Grid:
            return s.accel.grid->cell_box(n);
    }
    return std::nullopt;
}

}  // namespace accelscope
