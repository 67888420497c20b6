#include "core/bvh/bvh.h"

namespace accelscope {

void Bvh::compute_parents() {
    parents.assign(nodes.size(), kInvalidId);
    for (uint32_t i = 0; i < nodes.size(); ++i) {
        if (!nodes[i].is_leaf()) {
            parents[nodes[i].left()] = i;
            parents[nodes[i].right()] = i;
        }
    }
}

}  // namespace accelscope
