// The box overlay's measured values (render/box_overlay.h, from the Cost lab): set_measured maps
// values by node id to the boxes, the range filter draws exactly the boxes whose value lies in
// it, the histogram counts every box of the depth range once (zeros in the first bin), and a new
// tree clears the measures.
#include <cmath>

#include "assets/procedural.h"
#include "core/bvh/build/build.h"
#include "gl_test_context.h"
#include "render/box_overlay.h"

using namespace accelscope;

class BoxMeasuredTest : public test::GlTest {};

TEST_F(BoxMeasuredTest, FilterAndHistogramFollowTheMeasuredValues) {
    BoxOverlay overlay;
    ASSERT_EQ(overlay.init(), "");
    const Scene scene = make_sphere(3000);
    const Bvh bvh = build_bvh(scene, BvhBuildParams{});
    overlay.set_tree(bvh);
    const size_t n = overlay.nodes().size();
    ASSERT_GT(n, 100u);
    EXPECT_FALSE(overlay.has_measured(BoxColorMode::Visits));
    // Visits: node id modulo 50 (zeros included); EPO: the id itself.
    std::vector<double> visits(n), epo(n);
    for (size_t i = 0; i < n; ++i) visits[i] = double(i % 50), epo[i] = double(i);
    overlay.set_measured(epo, visits);
    EXPECT_TRUE(overlay.has_measured(BoxColorMode::Visits));
    BoxSelection sel;
    sel.depth_min = 0;
    sel.depth_max = 64;
    sel.mode = BoxColorMode::Visits;
    sel.value_min = 10.0;
    sel.value_max = 19.0;
    overlay.select(sel);
    size_t expected = 0;
    for (const OverlayNode& node : overlay.nodes())
        expected += visits[node.id] >= 10.0 && visits[node.id] <= 19.0;
    EXPECT_EQ(overlay.instance_count(), expected);
    BoxValueRange range;
    const std::vector<float> h = overlay.value_histogram(BoxColorMode::Visits, 16, range);
    double total = 0.0;
    for (float c : h) total += c;
    EXPECT_EQ(total, double(n));  // every box of the depth range, before the filter
    size_t zeros = 0;
    for (const OverlayNode& node : overlay.nodes()) zeros += visits[node.id] == 0.0;
    EXPECT_EQ(h[0], float(zeros));
    EXPECT_EQ(range.lo, 1.0);
    EXPECT_EQ(range.hi, 49.0);
    // EPO as the colouring value: the filter follows it.
    sel.mode = BoxColorMode::EpoShare;
    sel.value_min = 0.0;
    sel.value_max = 99.0;
    overlay.select(sel);
    EXPECT_EQ(overlay.instance_count(), 100u);
    // A gpu-sah tree's build phases (one workgroup: 1, many: 2) filter like any value.
    std::vector<uint8_t> phase(n, 0);
    for (size_t i = 0; i < n; i += 7) phase[i] = 1;
    EXPECT_FALSE(overlay.has_measured(BoxColorMode::BuildPhase));
    overlay.set_build_phase(phase);
    EXPECT_TRUE(overlay.has_measured(BoxColorMode::BuildPhase));
    sel.mode = BoxColorMode::BuildPhase;
    sel.value_min = 1.5;
    sel.value_max = 2.0;
    overlay.select(sel);
    EXPECT_EQ(overlay.instance_count(), (n + 6) / 7);
    for (uint32_t i = 0; i < n; ++i)
        EXPECT_EQ(overlay.node_value(i, BoxColorMode::BuildPhase),
                  1.0 + phase[overlay.nodes()[i].id]);
    // A new tree: no measures until the lab measures it, no phases until a gpu-sah build.
    overlay.set_tree(bvh);
    EXPECT_FALSE(overlay.has_measured(BoxColorMode::EpoShare));
    EXPECT_FALSE(overlay.has_measured(BoxColorMode::BuildPhase));
    EXPECT_EQ(debug().errors(), 0u);
}
