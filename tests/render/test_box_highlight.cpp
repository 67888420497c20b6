// Selecting a node highlights its subtree in the box overlay: the selected box turns white, the
// other boxes outside the subtree are dimmed (or hidden), and clearing the selection restores the
// image.
#include <algorithm>
#include <utility>
#include <vector>

#include "assets/procedural.h"
#include "core/bvh/build/build.h"
#include "gl_test_context.h"
#include "render/readback.h"
#include "render/scene_view.h"

using namespace accelscope;

namespace {

constexpr uint32_t kW = 200, kH = 125;
const Rgba8 kWhite{255, 255, 255, 255};
const Rgba8 kMagenta{255, 0, 255, 255};
const Rgba8 kDimMagenta{76, 0, 76, 255};  // 255 * 0.3

size_t count(const Image& img, Rgba8 c) {
    return size_t(std::count(img.pixels.begin(), img.pixels.end(), c));
}

class BoxHighlightTest : public test::GlTest {};

TEST_F(BoxHighlightTest, SelectingANodeChangesTheOverlay) {
    auto target = make_target(kW, kH);
    SceneView view;
    ASSERT_EQ(view.init(), "");
    const Scene scene = make_sphere(2000);
    const Bvh bvh = build_bvh(scene, BvhBuildParams{});
    view.mesh().upload(scene);
    view.camera().reset(scene.bounds);
    view.boxes().set_tree(bvh);
    BoxSelection sel;
    sel.depth_min = 0;
    sel.depth_max = 4;
    sel.color_by_depth = false;
    sel.color = glm::vec3(1, 0, 1);
    view.boxes().select(sel);
    ViewSettings s;
    s.show_mesh = false;
    auto frame = [&] {
        view.draw(kW, kH, s);
        return read_framebuffer(kW, kH);
    };
    const Image plain = frame();
    EXPECT_EQ(count(plain, kWhite), 0u);
    EXPECT_EQ(count(plain, kDimMagenta), 0u);

    view.boxes().highlight(1);  // the root's left child: its subtree lit, the rest dimmed
    EXPECT_EQ(view.boxes().highlighted(), 1u);
    const Image lit = frame();
    EXPECT_NE(lit.pixels, plain.pixels);
    EXPECT_GT(count(lit, kWhite), 50u) << "the selected box is drawn white";
    EXPECT_GT(count(lit, kDimMagenta), 50u) << "boxes outside the subtree are dimmed";
    EXPECT_GT(count(lit, kMagenta), 50u) << "the subtree below the node keeps its colour";

    // Hidden instead of dimmed: the dimmed boxes vanish, the subtree stays as it was, and only
    // the subtree's boxes within the depth range are instances.
    const size_t all_instances = view.boxes().instance_count();
    BoxSelection hide = sel;
    hide.hide_unlit = true;
    view.boxes().select(hide);
    const Image hidden = frame();
    EXPECT_EQ(count(hidden, kDimMagenta), 0u) << "boxes outside the subtree are hidden";
    EXPECT_GT(count(hidden, kWhite), 50u);
    EXPECT_GT(count(hidden, kMagenta), 50u);
    // Node 1's subtree within depths 1..4: 1 + 2 + 4 + 8 nodes when it is that deep and full.
    size_t subtree = 0;
    std::vector<std::pair<uint32_t, uint32_t>> stack{{1u, 1u}};
    while (!stack.empty()) {
        const auto [n, d] = stack.back();
        stack.pop_back();
        if (d > sel.depth_max) continue;
        ++subtree;
        if (!bvh.nodes[n].is_leaf()) {
            stack.push_back({bvh.nodes[n].left(), d + 1});
            stack.push_back({bvh.nodes[n].right(), d + 1});
        }
    }
    EXPECT_EQ(view.boxes().instance_count(), subtree);
    EXPECT_LT(subtree, all_instances);
    view.boxes().select(sel);

    view.boxes().highlight(kInvalidId);
    EXPECT_EQ(frame().pixels, plain.pixels);
    // A new tree drops the highlight (node ids of the old tree mean nothing in it).
    view.boxes().highlight(2);
    view.boxes().set_tree(bvh);
    EXPECT_EQ(view.boxes().highlighted(), kInvalidId);
    EXPECT_EQ(debug().errors(), 0u);
}

}  // namespace
