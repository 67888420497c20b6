#include "core/accel/picking.h"

#include "core/grid/grid_queries.h"
#include "core/kdtree/kd_queries.h"

namespace accelscope {

Pick pick_pixel(const Scene& scene, const Bvh& bvh, const BvhIndex& index, const Camera& camera,
                uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
    return pick_pixel(scene, Accel::borrow(bvh), &index, camera, x, y, width, height);
}

Pick pick_pixel(const Scene& scene, const Accel& accel, const BvhIndex* bvh_index,
                const Camera& camera, uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
    Pick pick;
    if (x >= width || y >= height || accel.empty()) return pick;
    const Ray ray = camera.primary_ray(x, y, width, height);
    if (!intersect_closest(accel, default_traversal(accel.kind), scene.triangles.data(), ray,
                           pick.hit))
        return pick;
    const glm::vec3 p = ray.origin + pick.hit.t * ray.dir;
    switch (accel.kind) {
        case StructureKind::Bvh:
            if (bvh_index && pick.hit.prim < bvh_index->prim_leaf.size())
                pick.leaf = bvh_index->prim_leaf[pick.hit.prim];
            break;
        case StructureKind::Kdtree:
            pick.leaf = kd_leaf_at(*accel.kd, p);
            break;
        case StructureKind::Grid:
            pick.leaf = grid_cell_at(*accel.grid, p);
            break;
    }
    return pick;
}

}  // namespace accelscope
