#include "core/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "core/accel/traversals.h"
#include "core/render/pixel_shading.h"
#include "core/render/tile_loop.h"

namespace accelscope {

namespace {

// The picture modes: a tile row at a time through a batch tracer (the packet traversals trace
// neighbouring pixels together, the others one by one), free of counting.
template <class BatchFn>
TileLoopResult trace_rows(const RenderSettings& s, const JobControl& job,
                          std::vector<PixelSample>& samples, BatchFn&& closest_batch) {
    const CameraRays pixel_ray(s.camera, s.width, s.height);
    return for_each_tile(s.width, s.height, s.tile, job, [&](const TileRect& r) {
        std::vector<Ray> rays(r.x1 - r.x0);
        std::vector<Hit> hits(rays.size());
        for (uint32_t y = r.y0; y < r.y1; ++y) {
            for (uint32_t x = r.x0; x < r.x1; ++x) rays[x - r.x0] = pixel_ray(x, y);
            std::fill(hits.begin(), hits.end(), Hit{});
            closest_batch(rays.data(), hits.data(), rays.size());
            for (uint32_t x = r.x0; x < r.x1; ++x) {
                PixelSample& out = samples[size_t(y) * s.width + x];
                out.t = hits[x - r.x0].t;
                out.prim = hits[x - r.x0].prim;
            }
        }
    });
}

// The null observer for the picture modes keeps their hot loop free of counting; the heatmap
// modes count per pixel with a fresh CountingObserver each.
template <class Observer>
TileLoopResult trace_primary(const Scene& scene, const Accel& accel, const RenderSettings& s,
                             const JobControl& job, std::vector<PixelSample>& samples) {
    const Triangle* tris = scene.triangles.data();
    const CameraRays pixel_ray(s.camera, s.width, s.height);
    const TraversalEntries& run = traversal_for(accel, s.traversal).run;
    const void* structure = accel.data();
    if constexpr (!Observer::kEnabled) {
        return trace_rows(s, job, samples, [&](const Ray* rays, Hit* hits, size_t n) {
            run.closest_batch(structure, tris, rays, hits, n);
        });
    } else {
        return for_each_pixel_tiled(s.width, s.height, s.tile, job, [&](uint32_t x, uint32_t y) {
            const Ray ray = pixel_ray(x, y);
            Hit hit;
            Observer obs;
            run.closest_counted(structure, tris, ray, hit, obs);
            PixelSample& out = samples[size_t(y) * s.width + x];
            out.t = hit.t;
            out.prim = hit.prim;
            out.box_tests = uint32_t(obs.box_tests);
            out.prim_tests = uint32_t(obs.prim_tests);
        });
    }
}

// Shades the traced samples into the result (both render()s, through render_samples).
RenderResult finish(const Scene& scene, const RenderSettings& settings,
                    const std::vector<PixelSample>& samples, const TileLoopResult& traced,
                    std::chrono::steady_clock::time_point start);

}  // namespace

RenderResult render(const Scene& scene, const Accel& accel, const RenderSettings& settings,
                    const JobControl& job) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<PixelSample> samples(size_t(settings.width) * settings.height);
    const TileLoopResult traced =
        is_heatmap(settings.mode)
            ? trace_primary<CountingObserver>(scene, accel, settings, job, samples)
            : trace_primary<NullObserver>(scene, accel, settings, job, samples);
    return finish(scene, settings, samples, traced, start);
}

RenderResult render_samples(const Scene& scene, const RenderSettings& settings,
                            std::span<const PixelSample> samples, double seconds) {
    RenderResult result;
    resolve_image(scene, settings, samples, result);
    result.rays = samples.size();
    result.complete = true;
    result.seconds = seconds;
    return result;
}

namespace {

RenderResult finish(const Scene& scene, const RenderSettings& settings,
                    const std::vector<PixelSample>& samples, const TileLoopResult& traced,
                    std::chrono::steady_clock::time_point start) {
    RenderResult result = render_samples(scene, settings, samples, 0.0);
    result.rays = traced.pixels_done;
    result.complete = traced.complete();
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace

RenderResult render(const Scene& scene, const ExternalTracer& tracer,
                    const RenderSettings& settings, const JobControl& job) {
    if (is_heatmap(settings.mode)) return RenderResult{};  // no counts to show
    const auto start = std::chrono::steady_clock::now();
    std::vector<PixelSample> samples(size_t(settings.width) * settings.height);
    const TileLoopResult traced = trace_rows(
        settings, job, samples,
        [&](const Ray* rays, Hit* hits, size_t n) { tracer.closest_batch(rays, hits, n); });
    return finish(scene, settings, samples, traced, start);
}

}  // namespace accelscope
