#include "core/bvh/build/build_prims.h"

#include <tbb/parallel_for.h>

namespace accelscope {

BuildPrims make_build_prims(const Scene& scene) {
    BuildPrims p;
    p.boxes.resize(scene.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, scene.size(), 1 << 14), [&](const auto& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
            p.boxes[i] = scene.triangles[i].bounds();
        }
    });
    return p;
}

BuildPrims make_build_prims(const std::vector<Aabb>& boxes) {
    BuildPrims p;
    p.boxes.assign(boxes.begin(), boxes.end());
    return p;
}

}  // namespace accelscope
