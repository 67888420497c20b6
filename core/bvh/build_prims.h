#pragma once
// What a BVH builder sees of the scene: one box and one centroid per primitive. Builders work on
// boxes only, so the same builders serve triangles, instances or any other primitive type.
#include "core/geometry/aabb.h"
#include "core/scene/scene.h"

#include <vector>

namespace accelscope {

struct BuildPrims {
    std::vector<Aabb> boxes;
    std::vector<glm::vec3> centroids;  // box centres (what every builder splits on)
    size_t size() const { return boxes.size(); }
};

BuildPrims make_build_prims(const Scene& scene);
BuildPrims make_build_prims(const std::vector<Aabb>& boxes);

}  // namespace accelscope
