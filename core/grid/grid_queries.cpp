#include "core/grid/grid_queries.h"

#include "core/geometry/ray.h"  // kInvalidId

namespace accelscope {

std::vector<uint32_t> nonempty_cells(const Grid& grid) {
    std::vector<uint32_t> out;
    if (grid.empty()) return out;
    for (uint32_t c = 0; c < grid.cell_count(); ++c)
        if (grid.cell_ref_count(c) > 0) out.push_back(c);
    return out;
}

uint32_t grid_cell_at(const Grid& grid, const glm::vec3& p) {
    if (grid.empty()) return kInvalidId;
    return grid.cell_index(grid.coord(0, p.x), grid.coord(1, p.y), grid.coord(2, p.z));
}

}  // namespace accelscope
