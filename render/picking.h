#pragma once
// Picking in the 3D view: the primary ray of the core camera through the clicked pixel (the same
// ray the CPU renderer traces there), its closest hit, and the leaf holding the hit triangle.
#include "core/bvh/bvh.h"
#include "core/render/camera.h"
#include "core/scene/scene.h"
#include "render/node_queries.h"

#include <cstdint>

namespace accelscope {

struct Pick {
    Hit hit;                     // hit.prim = kInvalidId when the ray misses
    uint32_t leaf = kInvalidId;  // the leaf holding hit.prim
};

// Pixel (x, y) of a width x height view, y = 0 at the top.
Pick pick_pixel(const Scene& scene, const Bvh& bvh, const BvhIndex& index, const Camera& camera,
                uint32_t x, uint32_t y, uint32_t width, uint32_t height);

}  // namespace accelscope
