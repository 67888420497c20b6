#include "render/picking.h"

#include "core/bvh/traverse_stack.h"

namespace accelscope {

Pick pick_pixel(const Scene& scene, const Bvh& bvh, const BvhIndex& index, const Camera& camera,
                uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
    Pick pick;
    if (x >= width || y >= height || bvh.empty()) return pick;
    const Ray ray = camera.primary_ray(x, y, width, height);
    if (intersect_closest(bvh, scene.triangles.data(), ray, pick.hit) && pick.hit.prim < index.prim_leaf.size())
        pick.leaf = index.prim_leaf[pick.hit.prim];
    return pick;
}

}  // namespace accelscope
