#pragma once
// Picking in the 3D view: the primary ray of the core camera through the clicked pixel (the same
// ray the CPU renderer traces there), its closest hit, and the part of the structure it selects:
// a BVH's leaf holding the hit triangle, a kd-tree's leaf whose voxel contains the hit point, a
// grid's cell containing the hit point.
#include <cstdint>

#include "core/accel/accel.h"
#include "core/bvh/bvh.h"
#include "core/bvh/stats/node_queries.h"
#include "core/render/camera.h"
#include "core/scene/scene.h"

namespace accelscope {

struct Pick {
    Hit hit;                     // hit.prim = kInvalidId when the ray misses
    uint32_t leaf = kInvalidId;  // the BVH / kd-tree leaf or the grid cell selected
};

// Pixel (x, y) of a width x height view, y = 0 at the top.
Pick pick_pixel(const Scene& scene, const Bvh& bvh, const BvhIndex& index, const Camera& camera,
                uint32_t x, uint32_t y, uint32_t width, uint32_t height);
// Any kind; `bvh_index` is needed (and read) only for a BVH.
Pick pick_pixel(const Scene& scene, const Accel& accel, const BvhIndex* bvh_index,
                const Camera& camera, uint32_t x, uint32_t y, uint32_t width, uint32_t height);

}  // namespace accelscope
