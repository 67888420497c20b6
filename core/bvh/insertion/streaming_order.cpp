#include "core/bvh/insertion/streaming_order.h"

#include <algorithm>
#include <numeric>

namespace accelscope {

std::vector<uint32_t> nearest_first_order(const BuildPrims& prims, const glm::vec3& eye) {
    std::vector<float> d(prims.size());
    for (size_t i = 0; i < prims.size(); ++i) {
        const glm::vec3 v = prims.centroid(i) - eye;
        d[i] = glm::dot(v, v);
    }
    std::vector<uint32_t> ids(prims.size());
    std::iota(ids.begin(), ids.end(), 0u);
    std::sort(ids.begin(), ids.end(),
              [&](uint32_t a, uint32_t b) { return d[a] < d[b] || (d[a] == d[b] && a < b); });
    return ids;
}

ChunkRange chunk_range(size_t n, size_t chunks, size_t k) {
    chunks = std::max<size_t>(1, chunks);
    k = std::min(k, chunks);
    return {n * k / chunks, n * std::min(k + 1, chunks) / chunks};
}

}  // namespace accelscope
