#include "core/hybrid/default_constants.h"

namespace accelscope {

// Built-in constants, used without --constants. Calibrated on the development machine (2 cores
// shared with other builds, load average about 6, so the timings are noisy) on 2026-12-12 23:43
// UTC:
//   S=../shared/scenes
//   accelscope calibrate $S/architectural/dabrovic-sponza/sponza.obj $S/scanned/stanford-bunny.obj
//     $S/scanned/dragon_vrip.ply procedural:teapot-stadium $S/scanned/armadillo.off
//     $S/gltf/2CylinderEngine.glb $S/misc/pig.stl $S/scanned/dragon_vrip_res3.ply
//     $S/small/teapot.obj $S/small/primitives.gltf --threads 1 --json constants.json
// (defaults: 4096 random rays, lambda 4, best of 3). They describe one thread of that machine;
// recalibrate for another machine or thread count.
HybridConstants default_hybrid_constants() {
    HybridConstants k;
    k.grid_build_per_triangle = 2.081467992112731e-07;
    k.hier_build_cb = 4.607593569205838e-08;
    k.ray_model = {-12.876966088122463, 0.27095653216989407, 0.20527370557393718, 3};
    k.ray_kind = HybridRayKind::Random;
    k.sample_rays = 4096;
    k.lambda = 4.0f;
    k.threads = 1;
    k.scenes = 10;
    k.rms_log_residual = 0.24784185427283176;
    k.source = "built-in (10 shared scenes, 1 thread, 2026-12-12)";
    return k;
}

}  // namespace accelscope
