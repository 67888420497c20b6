#pragma once
// The CPU renderer over any structure (core/accel/accel.h): primary rays of the settings' camera,
// traced tile by tile with oneTBB (tile_loop.h), shaded in the selected mode (pixel_shading.h). The
// GUI's CPU view, `accelscope render` and the tests all call render().
#include <cstddef>
#include <span>
#include <string>

#include "core/accel/accel.h"
#include "core/bvh/bvh.h"
#include "core/job.h"
#include "core/render/pixel_shading.h"
#include "core/render/render_settings.h"
#include "core/scene/scene.h"

namespace accelscope {

// Renders settings.mode at settings.width x settings.height. Threads: the caller's task arena
// (tbb::task_arena or tbb::global_control). Progress is reported per finished tile; on a stop
// request the remaining tiles are skipped and the result has complete == false (its image shows
// the traced tiles, the rest as background). settings must be valid (see validate()).
// settings.traversal must be one of accel's kind (another kind's falls back to its default).
RenderResult render(const Scene& scene, const Accel& accel, const RenderSettings& settings,
                    const JobControl& job = {});
// A ray tracer from outside the traversal tables (the explorer's Embree view): closest hits of n
// rays on the calling thread (hits hold Hit{} on entry), called for tile rows from the tile
// loop's workers. It reports no test counts, so it renders the picture modes only.
struct ExternalTracer {
    virtual ~ExternalTracer() = default;
    virtual void closest_batch(const Ray* rays, Hit* hits, size_t n) const = 0;
    virtual std::string kernel() const = 0;  // what the view names it ("embree rtcIntersect1")
};

// render() with an external tracer; settings.traversal is ignored. A heatmap mode (is_heatmap)
// traces nothing and returns an empty, incomplete result.
RenderResult render(const Scene& scene, const ExternalTracer& tracer,
                    const RenderSettings& settings, const JobControl& job = {});

// The image of rays traced elsewhere (the GPU tracer): one sample per pixel, row-major, traced
// in `seconds`; shaded exactly as render() shades its own samples.
RenderResult render_samples(const Scene& scene, const RenderSettings& settings,
                            std::span<const PixelSample> samples, double seconds);

inline RenderResult render(const Scene& scene, const Bvh& bvh, const RenderSettings& settings,
                           const JobControl& job = {}) {
    return render(scene, Accel::borrow(bvh), settings, job);
}

}  // namespace accelscope
