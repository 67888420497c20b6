#pragma once
// Shading, kept apart from tracing and scheduling: a renderer of any structure fills one
// PixelSample per pixel (in the tile loop of tile_loop.h) and resolve_image() turns the samples
// into the picture of the selected mode. Modes that need image-wide numbers (the depth range,
// the heatmap scale) are why shading runs as a second pass over all samples.
#include <span>

#include "core/render/render_settings.h"
#include "core/scene/scene.h"

namespace accelscope {

// What tracing one primary ray produced.
struct PixelSample {
    float t = 0.0f;
    uint32_t prim = kInvalidId;              // kInvalidId: missed (or not traced)
    uint32_t box_tests = 0, prim_tests = 0;  // filled in heatmap modes only
};

// Image-wide values the per-pixel shading depends on.
struct ShadeRanges {
    float depth_near = 0.0f, depth_far = 0.0f;
    uint32_t heatmap_scale = 1;
};

inline constexpr Rgba8 kBackground{38, 38, 42, 255};
inline constexpr uint8_t kDepthNearGrey = 240, kDepthFarGrey = 64;

// The colour of one pixel in `mode`. `ray` is the primary ray that produced the sample.
Rgba8 shade_pixel(RenderMode mode, const Scene& scene, const Ray& ray, const PixelSample& sample,
                  const ShadeRanges& ranges);

// Fills result.image (and counts, hits, test totals, max_count, heatmap_scale and the depth range)
// from width * height samples in row-major order; draws the heatmap legend when asked.
void resolve_image(const Scene& scene, const RenderSettings& settings,
                   std::span<const PixelSample> samples, RenderResult& result);

}  // namespace accelscope
