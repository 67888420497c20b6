#include "core/wide/wide_bvh.h"

#include <algorithm>

#include "core/geometry/ray.h"

namespace accelscope {

template <int W>
uint32_t wide_node_id(const WideBvh<W>& b, uint32_t ref) {
    if (ref == kWideEmpty) return kInvalidId;
    if (!wide_is_leaf(ref)) return ref;
    const auto it = std::lower_bound(
        b.leaves.begin(), b.leaves.end(), ref,
        [](uint32_t a, uint32_t r) { return wide_first_block(a) < wide_first_block(r); });
    return uint32_t(b.nodes.size() + size_t(it - b.leaves.begin()));
}

template uint32_t wide_node_id<4>(const WideBvh<4>&, uint32_t);
template uint32_t wide_node_id<8>(const WideBvh<8>&, uint32_t);

}  // namespace accelscope
