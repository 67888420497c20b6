// Box colour modes, smooth normals, framing and the cached mesh pass.
#include <cmath>

#include "assets/procedural.h"
#include "core/bvh/build/build.h"
#include "core/bvh/stats/bvh_stats.h"
#include "core/bvh/stats/node_queries.h"
#include "gl_test_context.h"
#include "render/gl.h"
#include "render/readback.h"
#include "render/scene_view.h"

using namespace accelscope;

namespace {

constexpr uint32_t kW = 160, kH = 100;

class ViewModesTest : public test::SceneViewGlTest {
  protected:
    void SetUp() override {
        test::GlTest::SetUp();
        if (IsSkipped()) return;
        scene_ = make_sphere(2000);
        bvh_ = build_bvh(scene_, BvhBuildParams{});
        open_view(kW, kH, scene_);
        view_->boxes().set_tree(bvh_, cost_);
    }
    Image frame(const ViewSettings& s = {}) {
        view_->draw(kW, kH, s);
        return read_framebuffer(kW, kH);
    }
    SahCost cost_{1.0f, 1.5f};
    Scene scene_;
    Bvh bvh_;
};

TEST_F(ViewModesTest, ColourModesDifferAndSahTermsSumToTheCost) {
    BoxSelection sel;
    sel.depth_min = 0;
    sel.depth_max = 64;
    std::vector<std::vector<Rgba8>> colours;
    for (BoxColorMode m : {BoxColorMode::Depth, BoxColorMode::SahCost, BoxColorMode::PrimCount}) {
        sel.mode = m;
        view_->boxes().select(sel);
        colours.push_back(view_->boxes().node_colors());
        ASSERT_EQ(colours.back().size(), bvh_.nodes.size());
        if (m != BoxColorMode::Depth) {
            EXPECT_LT(view_->boxes().value_range().lo, view_->boxes().value_range().hi);
        }
    }
    EXPECT_NE(colours[0], colours[1]);
    EXPECT_NE(colours[0], colours[2]);
    EXPECT_NE(colours[1], colours[2]);
    double sum = 0.0;
    for (uint32_t n = 0; n < bvh_.nodes.size(); ++n)
        sum += view_->boxes().node_value(n, BoxColorMode::SahCost);
    EXPECT_NEAR(sum, sah_cost(bvh_, cost_), 1e-6 * sah_cost(bvh_, cost_));
    const BvhIndex index = index_bvh(bvh_, scene_.size());
    for (uint32_t n = 0; n < bvh_.nodes.size(); ++n)
        EXPECT_EQ(view_->boxes().node_value(n, BoxColorMode::PrimCount), double(index.prims[n]));
    // The drawn image changes with the mode too.
    ViewSettings s;
    sel.depth_max = 4;
    sel.mode = BoxColorMode::Depth;
    view_->boxes().select(sel);
    const Image by_depth = frame(s);
    sel.mode = BoxColorMode::SahCost;
    view_->boxes().select(sel);
    EXPECT_NE(frame(s).pixels, by_depth.pixels);
}

TEST_F(ViewModesTest, FrameAllPutsTheSceneBoxInsideTheViewport) {
    OrbitCamera& cam = view_->camera();
    cam.zoom(-20.0f);  // far away
    cam.pan(300.0f, -200.0f, float(kH));
    cam.frame(scene_.bounds, float(kW) / float(kH));
    const glm::mat4 vp = view_->view_projection(kW, kH);
    const glm::vec3 lo = scene_.bounds.min, hi = scene_.bounds.max;
    float max_extent = 0.0f;
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 p((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
        const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
        ASSERT_GT(clip.w, 0.0f);
        EXPECT_LE(std::abs(clip.x / clip.w), 1.0f);
        EXPECT_LE(std::abs(clip.y / clip.w), 1.0f);
        max_extent = std::max({max_extent, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
    }
    EXPECT_GT(max_extent, 0.4f);  // fitted, not a dot
}

TEST(SmoothNormals, ClosedSpherePointsOutward) {
    const Scene sphere = make_sphere(5000);
    const glm::vec3 centre = sphere.bounds.center();
    const std::vector<glm::vec3> normals = smooth_normals(sphere);
    ASSERT_EQ(normals.size(), sphere.size() * 3);
    for (size_t t = 0; t < sphere.size(); ++t) {
        const glm::vec3* v = &sphere.triangles[t].v0;
        for (size_t k = 0; k < 3; ++k)
            EXPECT_GT(glm::dot(normals[t * 3 + k], glm::normalize(v[k] - centre)), 0.9f) << t;
    }
}

TEST_F(ViewModesTest, CachedMeshPassMatchesUncachedAndCameraInvalidates) {
    BoxSelection sel;
    sel.depth_max = 3;
    view_->boxes().select(sel);
    for (bool smooth : {false, true}) {
        ViewSettings s;
        s.smooth = smooth;
        view_->set_mesh_cache(false);
        const Image uncached = frame(s);
        view_->set_mesh_cache(true);
        const Image first = frame(s);
        const uint64_t passes = view_->mesh_passes();
        const Image second = frame(s);  // from the cache
        EXPECT_EQ(view_->mesh_passes(), passes);
        EXPECT_EQ(first.pixels, uncached.pixels);
        EXPECT_EQ(second.pixels, uncached.pixels);
    }
    {
        // A box change redraws the boxes over the cached mesh pass, without a mesh pass.
        ViewSettings s;
        s.smooth = true;
        const Image still = frame(s);
        const uint64_t mesh = view_->mesh_passes(), boxes = view_->box_passes();
        EXPECT_EQ(frame(s).pixels, still.pixels);
        EXPECT_EQ(view_->box_passes(), boxes);  // the boxes-over-mesh image came from the cache
        BoxSelection other = sel;
        other.depth_max = 5;
        view_->boxes().select(other);
        const Image deeper = frame(s);
        EXPECT_EQ(view_->mesh_passes(), mesh);
        EXPECT_EQ(view_->box_passes(), boxes + 1);
        EXPECT_NE(deeper.pixels, still.pixels);
        view_->set_mesh_cache(false);
        EXPECT_EQ(frame(s).pixels, deeper.pixels);
        view_->set_mesh_cache(true);
        view_->boxes().select(sel);
    }
    ViewSettings s;
    s.smooth = true;
    const Image before = frame(s);
    const uint64_t passes = view_->mesh_passes();
    view_->camera().orbit(40.0f, 0.0f);
    const Image moved = frame(s);
    EXPECT_EQ(view_->mesh_passes(), passes + 1);
    EXPECT_NE(moved.pixels, before.pixels);
    view_->set_mesh_cache(false);
    EXPECT_EQ(frame(s).pixels, moved.pixels);
    s.smooth = false;  // shading change invalidates too
    view_->set_mesh_cache(true);
    const Image flat = frame(s);
    EXPECT_NE(flat.pixels, moved.pixels);
    EXPECT_EQ(debug().errors(), 0u);
}

}  // namespace
