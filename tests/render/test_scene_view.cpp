// The 3D view on real pixels: the raster camera agrees with the CPU camera, the box overlay draws
// where the mesh is, depth-tested, and the depth range and leaves-only selection change the image.
#include <algorithm>
#include <cmath>

#include "assets/procedural.h"
#include "core/brute_force.h"
#include "core/bvh/build/build.h"
#include "core/bvh/stats/bvh_stats.h"
#include "core/bvh/stats/node_queries.h"
#include "gl_test_context.h"
#include "render/gl.h"
#include "render/readback.h"
#include "render/scene_view.h"

using namespace accelscope;

namespace {

constexpr uint32_t kW = 200, kH = 125;
const Rgba8 kMagenta{255, 0, 255, 255};  // the boxes' colour: grey mesh shading never makes it

class SceneViewTest : public test::SceneViewGlTest {
  protected:
    void SetUp() override {
        test::GlTest::SetUp();
        if (IsSkipped()) return;
        scene_ = make_sphere(2000);
        bvh_ = build_bvh(scene_, BvhBuildParams{});
        open_view(kW, kH, scene_);
        view_->boxes().set_tree(bvh_);
    }
    Image draw(const BoxSelection& sel, bool mesh = true, bool boxes = true) {
        view_->boxes().select(sel);
        ViewSettings s;
        s.show_mesh = mesh;
        s.show_boxes = boxes;
        view_->draw(kW, kH, s);
        return read_framebuffer(kW, kH);
    }
    static BoxSelection magenta(uint32_t dmin, uint32_t dmax) {
        BoxSelection s;
        s.depth_min = dmin;
        s.depth_max = dmax;
        s.color_by_depth = false;
        s.color = glm::vec3(1, 0, 1);
        return s;
    }
    Rgba8 background() const {
        const glm::vec3 c = ViewSettings{}.background * 255.0f + 0.5f;
        return Rgba8{uint8_t(c.r), uint8_t(c.g), uint8_t(c.b), 255};
    }

    Scene scene_;
    Bvh bvh_;
};

size_t count(const Image& img, Rgba8 c) {
    return size_t(std::count(img.pixels.begin(), img.pixels.end(), c));
}

TEST_F(SceneViewTest, RasterCoverageMatchesCpuCamera) {
    const Image raster = draw(magenta(0, 0), true, false);
    const CameraRays rays(view_->camera().camera(), kW, kH);
    size_t disagree = 0, covered = 0;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            Hit hit;
            const bool cpu = brute_force_closest(scene_, rays(x, y), hit);
            const bool gpu = raster.at(x, y) != background();
            covered += cpu;
            disagree += cpu != gpu;
        }
    EXPECT_GT(covered, size_t(kW * kH / 10));
    // Only silhouette pixels may differ (rasterisation rule vs. ray through the pixel centre).
    EXPECT_LT(disagree, covered / 50) << disagree << " of " << covered << " covered pixels differ";
    EXPECT_EQ(debug().errors(), 0u);
}

TEST_F(SceneViewTest, RootBoxDrawnWhereTheMeshIsAndInsideItsProjection) {
    const Image mesh_only = draw(magenta(0, 0), true, false);
    const Image with_box = draw(magenta(0, 0));
    EXPECT_EQ(view_->boxes().instance_count(), 1u);
    // The root box projected to pixels (y = 0 at the top, like the image).
    const glm::mat4 vp = view_->view_projection(kW, kH);
    float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 p((c & 1) ? bvh_.nodes[0].bmax.x : bvh_.nodes[0].bmin.x,
                          (c & 2) ? bvh_.nodes[0].bmax.y : bvh_.nodes[0].bmin.y,
                          (c & 4) ? bvh_.nodes[0].bmax.z : bvh_.nodes[0].bmin.z);
        const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
        const float px = (clip.x / clip.w * 0.5f + 0.5f) * kW,
                    py = (0.5f - clip.y / clip.w * 0.5f) * kH;
        x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
    }
    size_t box_pixels = 0, over_mesh = 0, outside = 0;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            if (with_box.at(x, y) != kMagenta) continue;
            ++box_pixels;
            over_mesh += mesh_only.at(x, y) != background();
            outside +=
                float(x) < x0 - 2 || float(x) > x1 + 2 || float(y) < y0 - 2 || float(y) > y1 + 2;
        }
    EXPECT_GT(box_pixels, 100u);
    // The three edges at the corner nearest the eye lie in front of the sphere.
    EXPECT_GT(over_mesh, 10u);
    EXPECT_EQ(outside, 0u) << "box pixels outside the root box's projection [" << x0 << ", " << x1
                           << "] x [" << y0 << ", " << y1 << "]";
    EXPECT_EQ(debug().errors(), 0u);
}

TEST_F(SceneViewTest, MeshHidesBoxEdgesBehindIt) {
    const size_t without_mesh = count(draw(magenta(0, 0), false, true), kMagenta);
    const size_t with_mesh = count(draw(magenta(0, 0), true, true), kMagenta);
    // The far corner's edges run behind the sphere: depth testing must hide part of them.
    EXPECT_LT(with_mesh, without_mesh * 9 / 10) << with_mesh << " vs " << without_mesh;
    EXPECT_EQ(debug().errors(), 0u);
}

TEST_F(SceneViewTest, DepthRangeAndLeavesOnlyChangeTheImage) {
    const BvhStats stats = compute_stats(bvh_, SahCost{});
    const Image root = draw(magenta(0, 0));
    const Image to6 = draw(magenta(0, 6));
    EXPECT_NE(root.pixels, to6.pixels);
    EXPECT_GT(count(to6, kMagenta), count(root, kMagenta));
    BoxSelection leaves = magenta(0, stats.depth_max);
    leaves.leaves_only = true;
    const Image leaf_img = draw(leaves);
    EXPECT_EQ(view_->boxes().instance_count(), stats.leaves);
    EXPECT_NE(leaf_img.pixels, to6.pixels);
    draw(magenta(0, stats.depth_max));
    EXPECT_EQ(view_->boxes().instance_count(), stats.nodes);
    EXPECT_EQ(view_->boxes().tree_depth(), stats.depth_max);
    EXPECT_EQ(debug().errors(), 0u);
}

TEST_F(SceneViewTest, ColourByDepthUsesTheColourMap) {
    BoxSelection sel = magenta(0, 3);
    sel.color_by_depth = true;
    const Image img = draw(sel, false, true);
    EXPECT_EQ(count(img, kMagenta), 0u);
    for (uint32_t d = 0; d <= 3; ++d)
        EXPECT_GT(count(img, box_color(sel, d)), 0u) << "no box pixel of depth " << d;
    EXPECT_EQ(debug().errors(), 0u);
}

TEST_F(SceneViewTest, WireframeDrawsEdges) {
    view_->boxes().select(magenta(0, 0));
    ViewSettings s;
    s.show_boxes = false;
    view_->draw(kW, kH, s);
    const Image shaded = read_framebuffer(kW, kH);
    s.wireframe = true;
    view_->draw(kW, kH, s);
    const Image wire = read_framebuffer(kW, kH);
    EXPECT_NE(shaded.pixels, wire.pixels);
    EXPECT_EQ(debug().errors(), 0u);
}

TEST(NodeDepths, MatchStatistics) {
    const Scene scene = make_sphere(500);
    const Bvh bvh = build_bvh(scene, BvhBuildParams{});
    const std::vector<uint32_t> d = node_depths(bvh);
    ASSERT_EQ(d.size(), bvh.nodes.size());
    EXPECT_EQ(d[0], 0u);
    EXPECT_EQ(*std::max_element(d.begin(), d.end()), compute_stats(bvh, SahCost{}).depth_max);
    for (size_t i = 1; i < d.size(); ++i) EXPECT_EQ(d[i], d[bvh.parents[i]] + 1);
}

}  // namespace
