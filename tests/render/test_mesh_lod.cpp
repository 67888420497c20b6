// The raster view's level of detail (core/scene/mesh_lod.h, vertex clustering): the stand-in has at
// most the target's triangles, none degenerate or repeated, every vertex within one cell of the
// original surface (checked against a sphere's analytic radius), coarser grids give fewer
// triangles; and the scene view draws it exactly while the camera moves, the full mesh as soon as
// it stops (so the cached still image is the exact one).
#include <algorithm>
#include <glm/gtx/norm.hpp>
#include <set>
#include <tuple>

#include "assets/procedural.h"
#include "core/bvh/build/build.h"
#include "core/scene/mesh_lod.h"
#include "gl_test_context.h"

using namespace accelscope;

namespace {

constexpr float kRadius = 1.0f;

TEST(MeshLod, ClusteredSphereStaysOnTheSurfaceWithinACell) {
    const Scene sphere = make_sphere(20000, glm::vec3(0.0f), kRadius);
    size_t previous = sphere.size() + 1;
    for (uint32_t cells : {64u, 32u, 16u, 8u}) {
        const std::vector<Triangle> lod = cluster_simplify(sphere.triangles, sphere.bounds, cells);
        ASSERT_FALSE(lod.empty()) << cells;
        EXPECT_LT(lod.size(), previous) << "coarser grids keep fewer triangles";
        previous = lod.size();
        const float cell = 2.0f * kRadius / float(cells);
        std::set<std::tuple<float, float, float, float, float, float, float, float, float>> seen;
        for (const Triangle& t : lod) {
            EXPECT_GT(t.area(), 0.0f);
            for (const glm::vec3& v : {t.v0, t.v1, t.v2}) {
                // A cluster's mean lies inside its cell's part of the sphere's shell.
                EXPECT_NEAR(glm::length(v), kRadius, std::sqrt(3.0f) * cell) << cells;
                EXPECT_TRUE(sphere.bounds.contains(v));
            }
            EXPECT_TRUE(seen.insert({t.v0.x, t.v0.y, t.v0.z, t.v1.x, t.v1.y, t.v1.z, t.v2.x, t.v2.y,
                                     t.v2.z})
                            .second)
                << "no triangle twice";
        }
    }
}

TEST(MeshLod, SimplifyToRespectsTheTarget) {
    const Scene sphere = make_sphere(50000);
    for (size_t target : {500u, 5000u, 20000u}) {
        const std::vector<Triangle> lod = simplify_to(sphere.triangles, sphere.bounds, target);
        EXPECT_LE(lod.size(), target);
        EXPECT_GT(lod.size(), target / 8) << "not far coarser than asked";
    }
    EXPECT_EQ(simplify_to(sphere.triangles, sphere.bounds, sphere.size()).size(), sphere.size());
    EXPECT_TRUE(cluster_simplify({}, sphere.bounds, 16).empty());
}

class MeshLodViewTest : public test::SceneViewGlTest {
  protected:
    void SetUp() override {
        SceneViewGlTest::SetUp();
        if (IsSkipped()) return;
        big_ = make_sphere(uint32_t(MeshRenderer::kLodThreshold + 20000));
        open_view(200, 150, big_);
    }
    Scene big_;
};

TEST_F(MeshLodViewTest, MovingFramesDrawTheStandInStillFramesTheFullMesh) {
    ASSERT_TRUE(view_->mesh().has_lod());
    EXPECT_LE(view_->mesh().lod_triangle_count(), MeshRenderer::kLodTriangles);
    ViewSettings s;
    s.show_boxes = false;
    view_->draw(200, 150, s);  // the first frame has no previous one: the full mesh
    EXPECT_EQ(view_->lod_passes(), 0u);
    view_->draw(200, 150, s);  // still: the cached full mesh
    const Image still = read_framebuffer(200, 150);
    EXPECT_EQ(view_->lod_passes(), 0u);
    EXPECT_EQ(view_->mesh_passes(), 1u);
    view_->camera().orbit(30.0f, 0.0f);
    view_->draw(200, 150, s);
    EXPECT_EQ(view_->lod_passes(), 1u) << "a moved camera draws the stand-in";
    view_->camera().orbit(-30.0f, 0.0f);
    view_->draw(200, 150, s);
    view_->draw(200, 150, s);
    EXPECT_EQ(view_->lod_passes(), 2u);
    EXPECT_EQ(read_framebuffer(200, 150).pixels, still.pixels)
        << "stopped: exactly the full mesh again";
    // Off: every pass draws the full mesh.
    s.lod_while_moving = false;
    view_->camera().orbit(10.0f, 0.0f);
    view_->draw(200, 150, s);
    EXPECT_EQ(view_->lod_passes(), 2u);
    EXPECT_EQ(debug().errors(), 0u);
}

TEST_F(MeshLodViewTest, MovingFramesDrawTheShallowBoxesStillFramesAllOfThem) {
    const Bvh bvh = build_bvh(big_, BvhBuildParams{});
    view_->boxes().set_tree(bvh);
    BoxSelection sel;
    sel.depth_max = 12;
    view_->boxes().select(sel);
    ASSERT_GT(view_->boxes().instance_count(), ViewSettings::kMovingBoxes);
    ViewSettings s;
    view_->draw(200, 150, s);
    view_->draw(200, 150, s);
    const Image still = read_framebuffer(200, 150);
    view_->camera().orbit(25.0f, 0.0f);
    view_->draw(200, 150, s);
    const Image moving = read_framebuffer(200, 150);
    view_->camera().orbit(-25.0f, 0.0f);
    view_->draw(200, 150, s);  // moved back: still a moving frame (partial boxes, not kept)
    view_->draw(200, 150, s);  // still: every box again
    EXPECT_EQ(read_framebuffer(200, 150).pixels, still.pixels);
    EXPECT_NE(moving.pixels, still.pixels);
    // Without the level of detail every frame draws every box: the first still frame after the
    // move equals a frame that never moved.
    s.lod_while_moving = false;
    view_->draw(200, 150, s);
    EXPECT_EQ(read_framebuffer(200, 150).pixels, still.pixels);
    EXPECT_EQ(debug().errors(), 0u);
}

}  // namespace
