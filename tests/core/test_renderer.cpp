// The CPU renderer against references computed here independently: brute-force nearest hits for
// the picture modes, CountingObserver runs for the heatmaps, and the camera's definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <set>
#include <stop_token>
#include <tuple>

#include "assets/procedural.h"
#include "core/brute_force.h"
#include "core/bvh/build/build.h"
#include "core/bvh/traverse/traverse_stack.h"
#include "core/render/color_map.h"
#include "core/render/heatmap_legend.h"
#include "core/render/pixel_shading.h"
#include "core/render/renderer.h"
#include "core/render/text_overlay.h"
#include "core/render/tile_loop.h"

using namespace accelscope;

namespace {

constexpr uint32_t kW = 64, kH = 48;

// A small soup seen from the benchmark camera: both hits and misses on screen, a few hundred
// triangles so every pixel can be checked against brute force in milliseconds.
class RendererTest : public ::testing::Test {
  protected:
    void SetUp() override {
        scene_ = make_random_soup(400, 11);
        bvh_ = build_bvh(scene_, BvhBuildParams{});
        camera_ = Camera::benchmark(scene_.bounds);
    }
    RenderSettings settings(RenderMode mode) const {
        RenderSettings s;
        s.mode = mode;
        s.width = kW;
        s.height = kH;
        s.camera = camera_;
        s.tile = 8;
        return s;
    }
    Hit brute(uint32_t x, uint32_t y) const {
        Hit h;
        brute_force_closest(scene_, camera_.primary_ray(x, y, kW, kH), h);
        return h;
    }

    Scene scene_;
    Bvh bvh_;
    Camera camera_;
};

uint32_t luminance_sum(const Rgba8& c) { return uint32_t(c.r) + c.g + c.b; }

}  // namespace

TEST(Camera, BenchmarkDefinition) {
    const Aabb b{glm::vec3(0.0f), glm::vec3(2.0f, 4.0f, 6.0f)};
    const Camera c = Camera::benchmark(b);
    EXPECT_EQ(c.target, b.center());
    EXPECT_EQ(c.eye, b.center() + b.extent());  // eye = c + (max - min)
    EXPECT_EQ(c.up, glm::vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(c.vfov_degrees, 60.0f);
    const glm::vec3 forward = glm::normalize(c.target - c.eye);

    // The ray through the centre of the middle pixel of an odd-sized image is the view direction.
    const Ray mid = c.primary_ray(2, 1, 5, 3);
    EXPECT_EQ(mid.origin, c.eye);
    EXPECT_EQ(mid.tmin, 0.0f);
    EXPECT_NEAR(glm::dot(mid.dir, forward), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(mid.dir), 1.0f, 1e-6f);

    // Pixel centres: opposite corner pixels are symmetric about the view direction, and the
    // top edge of the field of view (30 degrees up) lies half a pixel above the top row's ray.
    const uint32_t w = 8, h = 4;
    const Ray tl = c.primary_ray(0, 0, w, h), br = c.primary_ray(w - 1, h - 1, w, h);
    EXPECT_NEAR(glm::dot(tl.dir, forward), glm::dot(br.dir, forward), 1e-6f);
    const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
    const glm::vec3 cam_up = glm::cross(right, forward);
    const Ray top_mid_left = c.primary_ray(w / 2 - 1, 0, w, h);
    const float tan_half = std::tan(glm::radians(30.0f));
    const float py = glm::dot(top_mid_left.dir, cam_up) / glm::dot(top_mid_left.dir, forward);
    EXPECT_NEAR(py, tan_half * (1.0f - 1.0f / float(h)), 1e-5f);

    // y = 0 is the top row: its rays point more up than those of the bottom row; x = 0 is left.
    EXPECT_GT(glm::dot(c.primary_ray(3, 0, w, h).dir, glm::vec3(0, 1, 0)),
              glm::dot(c.primary_ray(3, h - 1, w, h).dir, glm::vec3(0, 1, 0)));
    EXPECT_LT(glm::dot(c.primary_ray(0, 2, w, h).dir, right), 0.0f);
    EXPECT_GT(glm::dot(c.primary_ray(w - 1, 2, w, h).dir, right), 0.0f);
}

TEST(RenderModes, NamesRoundTrip) {
    EXPECT_EQ(render_modes().size(), 6u);
    for (RenderMode m : render_modes()) EXPECT_EQ(parse_render_mode(render_mode_name(m)), m);
    EXPECT_EQ(parse_render_mode("prim-id"), RenderMode::PrimId);
    EXPECT_FALSE(parse_render_mode("primid").has_value());
    EXPECT_EQ(render_mode_names(), "shaded, depth, normal, prim-id, box-tests, prim-tests");
    EXPECT_TRUE(is_heatmap(RenderMode::BoxTests));
    EXPECT_FALSE(is_heatmap(RenderMode::Depth));
}

TEST(RenderSettingsValidate, NamesTheParameter) {
    RenderSettings s;
    s.camera = Camera::benchmark(Aabb{glm::vec3(0.0f), glm::vec3(1.0f)});
    EXPECT_EQ(validate(s), "");
    s.width = 0;
    EXPECT_NE(validate(s).find("width = 0"), std::string::npos);
    s.width = 16;
    s.tile = 0;
    EXPECT_NE(validate(s).find("tile"), std::string::npos);
}

TEST(TileLoop, VisitsEveryPixelOnce) {
    const uint32_t w = 37, h = 23;
    std::vector<std::atomic<int>> visits(w * h);
    std::atomic<int> reports{0};
    std::atomic<bool> saw_one{false};
    JobControl job;
    job.progress = [&](double f) {
        ++reports;
        if (f == 1.0) saw_one = true;
    };
    const TileLoopResult r =
        for_each_pixel_tiled(w, h, 8, job, [&](uint32_t x, uint32_t y) { ++visits[y * w + x]; });
    EXPECT_TRUE(r.complete());
    EXPECT_EQ(r.tiles_total, 5u * 3u);
    EXPECT_EQ(r.pixels_done, uint64_t(w) * h);
    EXPECT_EQ(reports.load(), 15);
    EXPECT_TRUE(saw_one.load());
    for (const auto& v : visits) ASSERT_EQ(v.load(), 1);
}

TEST_F(RendererTest, PrimIdMatchesBruteForce) {
    const RenderResult r = render(scene_, bvh_, settings(RenderMode::PrimId));
    ASSERT_TRUE(r.complete);
    EXPECT_EQ(r.rays, uint64_t(kW) * kH);
    uint64_t hits = 0;
    for (uint32_t y = 0; y < kH; ++y) {
        for (uint32_t x = 0; x < kW; ++x) {
            const Hit h = brute(x, y);
            hits += h.valid();
            const Rgba8 expected = h.valid() ? hash_color(h.prim) : kBackground;
            ASSERT_EQ(r.image.at(x, y), expected) << "pixel " << x << "," << y;
        }
    }
    EXPECT_EQ(r.hits, hits);
    // The scene must exercise both branches.
    EXPECT_GT(hits, uint64_t(kW * kH / 10));
    EXPECT_LT(hits, uint64_t(kW * kH));
}

// An external tracer (the explorer's Embree view goes this way) draws through the same tile rows
// and shading: brute force behind it gives the image of the BVH; a heatmap traces nothing.
TEST_F(RendererTest, AnExternalTracerDrawsTheSamePicture) {
    struct BruteForce final : ExternalTracer {
        const Scene* scene;
        mutable std::atomic<uint64_t> rays{0};
        void closest_batch(const Ray* r, Hit* h, size_t n) const override {
            for (size_t i = 0; i < n; ++i) {
                EXPECT_FALSE(h[i].valid()) << "hits arrive as Hit{}";
                brute_force_closest(*scene, r[i], h[i]);
            }
            rays += n;
        }
        std::string kernel() const override { return "brute force"; }
    } tracer;
    tracer.scene = &scene_;
    for (RenderMode mode : {RenderMode::PrimId, RenderMode::Shaded, RenderMode::Depth}) {
        const RenderResult ours = render(scene_, bvh_, settings(mode));
        const RenderResult ext = render(scene_, tracer, settings(mode));
        ASSERT_TRUE(ext.complete);
        EXPECT_EQ(ext.rays, uint64_t(kW) * kH);
        EXPECT_EQ(ext.hits, ours.hits);
        EXPECT_TRUE(ext.image.pixels == ours.image.pixels) << render_mode_name(mode);
    }
    EXPECT_EQ(tracer.rays.load(), 3u * kW * kH);
    const RenderResult heat = render(scene_, tracer, settings(RenderMode::BoxTests));
    EXPECT_FALSE(heat.complete);
    EXPECT_EQ(heat.rays, 0u);
    EXPECT_EQ(tracer.rays.load(), 3u * kW * kH);
}

TEST_F(RendererTest, ShadedIsBackgroundOnMissesAndLambertOnHits) {
    const RenderResult r = render(scene_, bvh_, settings(RenderMode::Shaded));
    // One mesh, one tint: brightness must grow with |cos(normal, view)| (a headlight).
    std::vector<std::pair<float, uint32_t>> lit;
    for (uint32_t y = 0; y < kH; ++y) {
        for (uint32_t x = 0; x < kW; ++x) {
            const Hit h = brute(x, y);
            if (!h.valid()) {
                ASSERT_EQ(r.image.at(x, y), kBackground) << "pixel " << x << "," << y;
                continue;
            }
            const glm::vec3 n = glm::normalize(scene_.triangles[h.prim].geometric_normal());
            const float cos_view = std::abs(glm::dot(n, camera_.primary_ray(x, y, kW, kH).dir));
            lit.emplace_back(cos_view, luminance_sum(r.image.at(x, y)));
        }
    }
    ASSERT_GT(lit.size(), 100u);
    std::sort(lit.begin(), lit.end());
    for (size_t i = 1; i < lit.size(); ++i)
        ASSERT_LE(lit[i - 1].second, lit[i].second + 3) << "cos " << lit[i].first;  // rounding
    EXPECT_GT(lit.back().second, lit.front().second + 100);
}

TEST_F(RendererTest, NormalModeShowsFacingNormal) {
    const RenderResult r = render(scene_, bvh_, settings(RenderMode::Normal));
    int checked = 0;
    for (uint32_t y = 0; y < kH; y += 3) {
        for (uint32_t x = 0; x < kW; x += 3) {
            const Hit h = brute(x, y);
            if (!h.valid()) continue;
            glm::vec3 n = glm::normalize(scene_.triangles[h.prim].geometric_normal());
            if (glm::dot(n, camera_.primary_ray(x, y, kW, kH).dir) > 0.0f) n = -n;
            const glm::vec3 c = (n * 0.5f + 0.5f) * 255.0f;
            const Rgba8 p = r.image.at(x, y);
            EXPECT_NEAR(p.r, c.x, 1.0f);
            EXPECT_NEAR(p.g, c.y, 1.0f);
            EXPECT_NEAR(p.b, c.z, 1.0f);
            ++checked;
        }
    }
    EXPECT_GT(checked, 20);
}

TEST_F(RendererTest, DepthIsMonotonicInDistance) {
    const RenderResult r = render(scene_, bvh_, settings(RenderMode::Depth));
    std::vector<std::pair<float, uint8_t>> samples;
    for (uint32_t y = 0; y < kH; ++y) {
        for (uint32_t x = 0; x < kW; ++x) {
            const Hit h = brute(x, y);
            const Rgba8 p = r.image.at(x, y);
            if (!h.valid()) {
                ASSERT_EQ(p, kBackground);
                continue;
            }
            ASSERT_TRUE(p.r == p.g && p.g == p.b) << "depth is a grey ramp";
            samples.emplace_back(h.t, p.r);
        }
    }
    ASSERT_GT(samples.size(), 100u);
    std::sort(samples.begin(), samples.end());
    for (size_t i = 1; i < samples.size(); ++i)
        ASSERT_GE(samples[i - 1].second, samples[i].second) << "t " << samples[i].first;
    EXPECT_EQ(samples.front().second, kDepthNearGrey);
    EXPECT_EQ(samples.back().second, kDepthFarGrey);
    EXPECT_FLOAT_EQ(r.depth_near, samples.front().first);
    EXPECT_FLOAT_EQ(r.depth_far, samples.back().first);
}

TEST_F(RendererTest, HeatmapsMatchIndependentCounts) {
    for (RenderMode mode : {RenderMode::BoxTests, RenderMode::PrimTests}) {
        RenderSettings s = settings(mode);
        s.legend = false;  // compare every pixel with the colour map
        const RenderResult r = render(scene_, bvh_, s);
        std::vector<uint32_t> expected(kW * kH);
        uint64_t box_total = 0, prim_total = 0;
        for (uint32_t y = 0; y < kH; ++y) {
            for (uint32_t x = 0; x < kW; ++x) {
                CountingObserver obs;
                Hit h;
                intersect_closest_stack(bvh_, scene_.triangles.data(),
                                        camera_.primary_ray(x, y, kW, kH), h, obs);
                expected[y * kW + x] =
                    uint32_t(mode == RenderMode::BoxTests ? obs.box_tests : obs.prim_tests);
                box_total += obs.box_tests;
                prim_total += obs.prim_tests;
            }
        }
        const uint32_t max = *std::max_element(expected.begin(), expected.end());
        EXPECT_EQ(r.counts, expected) << render_mode_name(mode);
        EXPECT_EQ(r.max_count, max);
        EXPECT_EQ(r.heatmap_scale, max);
        EXPECT_EQ(r.box_tests, box_total);
        EXPECT_EQ(r.prim_tests, prim_total);
        std::set<std::tuple<int, int, int>> colours;
        for (uint32_t i = 0; i < kW * kH; ++i) {
            const Rgba8 p = r.image.pixels[i];
            ASSERT_EQ(p, viridis(float(expected[i]) / float(max)));
            colours.emplace(p.r, p.g, p.b);
        }
        EXPECT_GE(colours.size(), 5u) << "heatmap should not be uniform";
    }
}

TEST_F(RendererTest, FixedHeatmapScaleClamps) {
    RenderSettings s = settings(RenderMode::BoxTests);
    s.legend = false;
    s.heatmap_max = 4;
    const RenderResult r = render(scene_, bvh_, s);
    ASSERT_GT(r.max_count, 4u);
    EXPECT_EQ(r.heatmap_scale, 4u);
    for (uint32_t i = 0; i < kW * kH; ++i) {
        if (r.counts[i] >= 4) {
            ASSERT_EQ(r.image.pixels[i], viridis(1.0f));
        }
    }
}

TEST_F(RendererTest, StopRequestEndsRenderEarly) {
    // Already stopped: nothing is traced.
    std::stop_source stopped;
    stopped.request_stop();
    JobControl job;
    job.stop = stopped.get_token();
    RenderResult r = render(scene_, bvh_, settings(RenderMode::Shaded), job);
    EXPECT_FALSE(r.complete);
    EXPECT_EQ(r.rays, 0u);
    EXPECT_EQ(r.image.width, kW);

    // Stopped from the progress callback after the first tile of a large render.
    const Scene big = make_random_soup(20000, 5);
    const Bvh big_bvh = build_bvh(big, BvhBuildParams{});
    RenderSettings s;
    s.camera = Camera::benchmark(big.bounds);
    s.width = 1920;
    s.height = 1080;
    std::stop_source source;
    JobControl mid;
    mid.stop = source.get_token();
    mid.progress = [&](double) { source.request_stop(); };
    const auto t0 = std::chrono::steady_clock::now();
    r = render(big, big_bvh, s, mid);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_FALSE(r.complete);
    EXPECT_LT(r.rays, uint64_t(s.width) * s.height / 10);
    // Loose: shared CI machines; the ray count above is the real check. The sanitizers slow the
    // render 5-15x (ASan, niced beside builds, took 10 s once).
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
    EXPECT_LT(seconds, 60.0);
#else
    EXPECT_LT(seconds, 5.0);
#endif
}

TEST(TextOverlay, DrawsInsideItsExtent) {
    Image img(100, 40, Rgba8{0, 0, 0, 255});
    const TextExtent e = text_extent("0 42", 2);
    EXPECT_GT(e.width, 20);
    EXPECT_EQ(e.height, 18);  // 9 font units, descender room included
    draw_text(img, 5, 7, "0 42", Rgba8{255, 255, 255, 255}, 2);
    int lit = 0;
    for (uint32_t y = 0; y < img.height; ++y) {
        for (uint32_t x = 0; x < img.width; ++x) {
            if (img.at(x, y).r == 0) continue;
            ++lit;
            EXPECT_TRUE(int(x) >= 5 && int(x) < 5 + e.width && int(y) >= 7 && int(y) < 7 + e.height)
                << x << "," << y;
        }
    }
    EXPECT_GT(lit, 50);
}

TEST(HeatmapLegend, DrawnWhenItFitsWithWhiteTextOnDarkBox) {
    Image small(64, 48, Rgba8{128, 128, 128, 255});
    const Image before = small;
    EXPECT_FALSE(draw_heatmap_legend(small, 10, "box tests / pixel", false));
    EXPECT_EQ(small.pixels, before.pixels);

    Image img(640, 400, Rgba8{128, 128, 128, 255});
    ASSERT_TRUE(draw_heatmap_legend(img, 57, "box tests / pixel", false));
    // Everything sits in the bottom-right quadrant; it holds white text, a dark box and the bar's
    // two end colours.
    bool white = false, dark = false, low = false, high = false;
    for (uint32_t y = 0; y < img.height; ++y) {
        for (uint32_t x = 0; x < img.width; ++x) {
            const Rgba8 p = img.at(x, y);
            if (p == Rgba8{128, 128, 128, 255}) continue;
            ASSERT_TRUE(x >= img.width / 2 && y >= img.height / 2) << x << "," << y;
            white |= p == Rgba8{255, 255, 255, 255};
            dark |= p.r < 40 && p.g < 40 && p.b < 40;
            low |= p == viridis(0.0f);
            high |= p == viridis(1.0f);
        }
    }
    EXPECT_TRUE(white && dark && low && high);
}

TEST(ColorMap, ViridisEndsAndLightnessRamp) {
    EXPECT_EQ(viridis(0.0f), (Rgba8{68, 1, 84, 255}));
    EXPECT_EQ(viridis(1.0f), (Rgba8{253, 231, 37, 255}));
    EXPECT_EQ(viridis(-3.0f), viridis(0.0f));
    EXPECT_EQ(viridis(7.0f), viridis(1.0f));
    // Monotonic in (approximate) luminance: what makes the heatmap readable in grey.
    float prev = -1.0f;
    for (int i = 0; i <= 64; ++i) {
        const Rgba8 c = viridis(float(i) / 64.0f);
        const float lum = 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
        EXPECT_GE(lum, prev - 0.5f) << i;
        prev = lum;
    }
}
