#include "core/render/pixel_shading.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/render/color_map.h"
#include "core/render/heatmap_legend.h"

namespace accelscope {

namespace {

uint8_t to_u8(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

Rgba8 to_rgba(const glm::vec3& c) { return Rgba8{to_u8(c.x), to_u8(c.y), to_u8(c.z), 255}; }

// Unit geometric normal turned towards the viewer: the triangle test is two-sided and the winding
// of soups and many files is arbitrary, so only the facing normal describes what is seen.
glm::vec3 facing_normal(const Triangle& tri, const Ray& ray) {
    glm::vec3 n = glm::normalize(tri.geometric_normal());
    return glm::dot(n, ray.dir) > 0.0f ? -n : n;
}

uint32_t heatmap_count(RenderMode mode, const PixelSample& s) {
    return mode == RenderMode::BoxTests ? s.box_tests : s.prim_tests;
}

}  // namespace

Rgba8 shade_pixel(RenderMode mode, const Scene& scene, const Ray& ray, const PixelSample& sample,
                  const ShadeRanges& ranges) {
    if (is_heatmap(mode)) {
        return viridis(float(heatmap_count(mode, sample)) /
                       float(std::max(ranges.heatmap_scale, 1u)));
    }
    if (sample.prim == kInvalidId) return kBackground;
    switch (mode) {
        case RenderMode::Shaded: {
            // Headlight: the light sits at the eye, so |cos| between normal and view is Lambert's
            // term and nothing is ever in shadow. A light per-mesh tint tells meshes apart.
            const Triangle& tri = scene.triangles[sample.prim];
            const float cos_view =
                std::abs(glm::dot(glm::normalize(tri.geometric_normal()), ray.dir));
            const uint32_t mesh =
                sample.prim < scene.mesh_id.size() ? scene.mesh_id[sample.prim] : 0;
            const Rgba8 t = hash_color(mesh);
            const glm::vec3 tint = glm::vec3(t.r, t.g, t.b) / 255.0f;
            const glm::vec3 base = glm::mix(glm::vec3(0.85f), tint, 0.35f);
            return to_rgba(base * (0.12f + 0.88f * cos_view));
        }
        case RenderMode::Depth: {
            const float range = ranges.depth_far - ranges.depth_near;
            const float f = range > 0.0f ? (sample.t - ranges.depth_near) / range : 0.0f;
            const float g = float(kDepthNearGrey) + (float(kDepthFarGrey) - float(kDepthNearGrey)) *
                                                        std::clamp(f, 0.0f, 1.0f);
            const uint8_t v = uint8_t(std::lround(g));
            return Rgba8{v, v, v, 255};
        }
        case RenderMode::Normal:
            return to_rgba(facing_normal(scene.triangles[sample.prim], ray) * 0.5f + 0.5f);
        case RenderMode::PrimId:
            return hash_color(sample.prim);
        default:
            return kBackground;
    }
}

void resolve_image(const Scene& scene, const RenderSettings& settings,
                   std::span<const PixelSample> samples, RenderResult& result) {
    const uint32_t w = settings.width, h = settings.height;
    const bool heat = is_heatmap(settings.mode);
    // Image-wide numbers first: they are small sequential reductions next to tracing.
    float near = std::numeric_limits<float>::infinity(), far = 0.0f;
    result.hits = result.box_tests = result.prim_tests = 0;
    result.max_count = 0;
    for (const PixelSample& s : samples) {
        if (s.prim != kInvalidId) {
            ++result.hits;
            near = std::min(near, s.t);
            far = std::max(far, s.t);
        }
        result.box_tests += s.box_tests;
        result.prim_tests += s.prim_tests;
        if (heat) result.max_count = std::max(result.max_count, heatmap_count(settings.mode, s));
    }
    ShadeRanges ranges;
    if (result.hits > 0) {
        ranges.depth_near = near;
        ranges.depth_far = far;
    }
    if (heat) {
        ranges.heatmap_scale =
            settings.heatmap_max > 0 ? settings.heatmap_max : std::max(result.max_count, 1u);
        result.counts.resize(samples.size());
        for (size_t i = 0; i < samples.size(); ++i)
            result.counts[i] = heatmap_count(settings.mode, samples[i]);
    }
    result.depth_near = ranges.depth_near;
    result.depth_far = ranges.depth_far;
    result.heatmap_scale = heat ? ranges.heatmap_scale : 0;

    result.image = Image(w, h, kBackground);
    const CameraRays pixel_ray(settings.camera, w, h);
    tbb::parallel_for(uint32_t(0), h, [&](uint32_t y) {
        for (uint32_t x = 0; x < w; ++x) {
            const PixelSample& s = samples[size_t(y) * w + x];
            // Only the modes that look at the direction need the ray rebuilt.
            const bool needs_ray = s.prim != kInvalidId && (settings.mode == RenderMode::Shaded ||
                                                            settings.mode == RenderMode::Normal);
            const Ray ray = needs_ray ? pixel_ray(x, y) : Ray{};
            result.image.at(x, y) = shade_pixel(settings.mode, scene, ray, s, ranges);
        }
    });
    if (heat && settings.legend) {
        draw_heatmap_legend(result.image, ranges.heatmap_scale, heatmap_label(settings.mode),
                            result.max_count > ranges.heatmap_scale);
    }
}

}  // namespace accelscope
