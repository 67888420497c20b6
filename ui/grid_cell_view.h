#pragma once
// What the node inspector shows of a uniform grid cell (ALGORITHMS.md section 2): its
// coordinates, box and references. Gathered here, drawn by the panel.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/grid/grid.h"

namespace accelscope {

struct GridCellView {
    uint32_t cell = 0xffffffffu;  // out of range: nothing to show
    glm::uvec3 xyz{0u};
    Aabb box;
    uint32_t refs = 0;
    std::vector<uint32_t> prims;  // the referenced triangle ids, at most max_prims
};

GridCellView grid_cell_view(const Grid& grid, uint32_t cell, size_t max_prims);

}  // namespace accelscope
