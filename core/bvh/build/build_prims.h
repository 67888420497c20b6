#pragma once
// What a BVH builder sees of the scene: one box and one centroid per primitive. Builders work on
// boxes only, so the same builders serve triangles, instances or any other primitive type.
#include <vector>

#include "core/geometry/aabb.h"
#include "core/huge_page_allocator.h"
#include "core/scene/scene.h"

namespace accelscope {

struct BuildPrims {
    BigArray<Aabb> boxes;  // on huge pages: a build reads them in random order
    // Box centres, what every builder splits on; computed when needed rather than stored, which
    // keeps a big build's memory (and its first-touch page faults) smaller.
    glm::vec3 centroid(size_t i) const { return boxes[i].center(); }
    size_t size() const { return boxes.size(); }
};

BuildPrims make_build_prims(const Scene& scene);
BuildPrims make_build_prims(const std::vector<Aabb>& boxes);

}  // namespace accelscope
