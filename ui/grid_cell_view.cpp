#include "ui/grid_cell_view.h"

#include <algorithm>

namespace accelscope {

GridCellView grid_cell_view(const Grid& grid, uint32_t cell, size_t max_prims) {
    GridCellView v;
    if (grid.empty() || cell >= grid.cell_count()) return v;
    v.cell = cell;
    v.xyz = grid.cell_coords(cell);
    v.box = grid.cell_box(cell);
    v.refs = grid.cell_ref_count(cell);
    const auto first = grid.refs.begin() + grid.cell_start[cell];
    v.prims.assign(first, first + std::min<size_t>(v.refs, max_prims));
    return v;
}

}  // namespace accelscope
