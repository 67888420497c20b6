#include "core/scene/mesh_lod.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace accelscope {

std::vector<Triangle> cluster_simplify(std::span<const Triangle> tris, const Aabb& bounds,
                                       uint32_t cells) {
    cells = std::max(cells, 1u);
    const glm::vec3 ext = bounds.extent();
    const float longest = std::max({ext.x, ext.y, ext.z});
    if (tris.empty() || !(longest > 0.0f)) return {};
    const float inv = float(cells) / longest;
    const glm::uvec3 res = glm::max(glm::uvec3(glm::ceil(ext * inv)), glm::uvec3(1));
    const auto cell_of = [&](const glm::vec3& p) -> uint64_t {
        const glm::uvec3 c =
            glm::min(glm::uvec3(glm::max((p - bounds.min) * inv, glm::vec3(0.0f))), res - 1u);
        return (uint64_t(c.z) * res.y + c.y) * res.x + c.x;
    };
    // Corners sorted by cell: each run is one cluster, represented by its mean position.
    struct Corner {
        uint64_t cell;
        uint32_t index;  // triangle * 3 + corner
    };
    std::vector<Corner> corners(tris.size() * 3);
    for (size_t t = 0; t < tris.size(); ++t) {
        const glm::vec3* v = &tris[t].v0;
        for (uint32_t k = 0; k < 3; ++k) corners[t * 3 + k] = {cell_of(v[k]), uint32_t(t * 3 + k)};
    }
    std::sort(corners.begin(), corners.end(), [](const Corner& a, const Corner& b) {
        return a.cell < b.cell || (a.cell == b.cell && a.index < b.index);
    });
    std::vector<uint32_t> cluster(corners.size());
    std::vector<glm::vec3> position;
    for (size_t i = 0; i < corners.size();) {
        size_t j = i;
        glm::dvec3 sum(0.0);
        for (; j < corners.size() && corners[j].cell == corners[i].cell; ++j) {
            const uint32_t c = corners[j].index;
            sum += glm::dvec3((&tris[c / 3].v0)[c % 3]);
            cluster[c] = uint32_t(position.size());
        }
        position.push_back(glm::vec3(sum / double(j - i)));
        i = j;
    }
    // Triangles over three distinct clusters, each once (whatever its corner order or winding).
    std::vector<std::array<uint32_t, 4>> keep;  // sorted cluster ids, then the first corner's slot
    keep.reserve(tris.size() / 4);
    for (size_t t = 0; t < tris.size(); ++t) {
        std::array<uint32_t, 3> c{cluster[t * 3], cluster[t * 3 + 1], cluster[t * 3 + 2]};
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
        std::array<uint32_t, 3> s = c;
        std::sort(s.begin(), s.end());
        keep.push_back({s[0], s[1], s[2], uint32_t(t)});
    }
    std::sort(keep.begin(), keep.end());
    std::vector<Triangle> out;
    out.reserve(keep.size());
    for (size_t i = 0; i < keep.size(); ++i) {
        if (i > 0 && keep[i][0] == keep[i - 1][0] && keep[i][1] == keep[i - 1][1] &&
            keep[i][2] == keep[i - 1][2])
            continue;
        // The original corner order keeps the triangle's winding.
        const uint32_t t = keep[i][3];
        out.push_back(Triangle{position[cluster[t * 3]], position[cluster[t * 3 + 1]],
                               position[cluster[t * 3 + 2]]});
    }
    return out;
}

std::vector<Triangle> simplify_to(std::span<const Triangle> tris, const Aabb& bounds,
                                  size_t target) {
    if (tris.size() <= target) return std::vector<Triangle>(tris.begin(), tris.end());
    // A closed surface clustered with n cells across keeps about c * n^2 triangles: start near the
    // target's n and refine while the result stays within it.
    uint32_t cells = std::max(8u, uint32_t(std::sqrt(double(target)) / 2.0));
    std::vector<Triangle> best = cluster_simplify(tris, bounds, cells);
    while (best.size() > target && cells > 1) {
        cells /= 2;
        best = cluster_simplify(tris, bounds, cells);
    }
    for (int i = 0; i < 4; ++i) {
        const uint32_t finer = cells + cells / 2;
        std::vector<Triangle> next = cluster_simplify(tris, bounds, finer);
        if (next.size() > target) break;
        best = std::move(next);
        cells = finer;
    }
    return best;
}

}  // namespace accelscope
