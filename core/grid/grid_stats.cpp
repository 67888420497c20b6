#include "core/grid/grid_stats.h"

#include <algorithm>

namespace accelscope {

GridStats compute_grid_stats(const Grid& g, const SahCost& cost) {
    GridStats s;
    if (g.empty()) return s;
    s.res = g.res;
    s.cells = g.cell_count();
    s.references = g.refs.size();
    s.triangles = g.prim_count;
    s.memory_bytes = g.memory_bytes();
    for (uint64_t c = 0; c < s.cells; ++c) {
        const uint32_t n = g.cell_start[c + 1] - g.cell_start[c];
        s.nonempty_cells += n != 0;
        s.max_refs = std::max(s.max_refs, n);
    }
    s.refs_per_triangle = s.triangles ? double(s.references) / double(s.triangles) : 0.0;
    s.refs_per_nonempty = s.nonempty_cells ? double(s.references) / double(s.nonempty_cells) : 0.0;
    const glm::dvec3 d(g.cell_size);
    const glm::dvec3 e(g.bounds.extent());
    const double sa_cell = 2.0 * (d.x * d.y + d.y * d.z + d.z * d.x);
    const double sa_grid = 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
    // A box of zero area (all triangles on one line cannot happen: they have area) degenerates to
    // "every line through it meets the one cell".
    const double p_cell = sa_grid > 0.0 ? sa_cell / sa_grid : 1.0;
    s.expected_cells = double(s.cells) * p_cell;
    s.expected_refs = double(s.references) * p_cell;
    s.cost = double(cost.kt) * s.expected_cells + double(cost.ki) * s.expected_refs;
    return s;
}

}  // namespace accelscope
