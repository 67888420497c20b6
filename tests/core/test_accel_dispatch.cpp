// One dispatch over every structure and traversal (core/accel): the names round-trip and belong to
// their structure; every structure kind and traversal gives the same renderer image and the same
// closest hits as brute force (the CLI's render / bench / trace go through this dispatch); a
// traversal of another kind falls back to the structure's default; statistics of each kind.
#include <gtest/gtest.h>

#include "assets/procedural.h"
#include "core/accel/accel_build.h"
#include "core/brute_force.h"
#include "core/bvh/build/build.h"
#include "core/render/renderer.h"
#include "ray_sampling.h"

using namespace accelscope;

TEST(AccelDispatch, NamesRoundTripAndBelongToTheirStructure) {
    size_t n = 0;
    for (StructureKind k : structure_kinds()) {
        EXPECT_EQ(parse_structure(structure_name(k)), k);
        for (Traversal t : traversals_of(k)) {
            EXPECT_EQ(structure_of(t), k);
            EXPECT_EQ(parse_any_traversal(traversal_name(t)), t);
            ++n;
        }
        EXPECT_EQ(structure_of(default_traversal(k)), k);
    }
    EXPECT_EQ(n, all_traversals().size());
    EXPECT_FALSE(parse_any_traversal("zigzag"));
    EXPECT_FALSE(parse_structure("octree"));
    for (BvhTraversal t : bvh_traversals()) EXPECT_EQ(bvh_traversal(to_traversal(t)), t);
    for (KdTraversal t : kd_traversals()) EXPECT_EQ(kd_traversal(to_traversal(t)), t);
    EXPECT_EQ(
        all_traversal_names(),
        "stack, stack-axis, stackless, sequential, recursive, restart, push-down, ropes, dda");
}

TEST(AccelDispatch, EveryStructureAndTraversalGivesTheBruteForceHitsAndTheSameImage) {
    const Scene scene = make_default_scene();
    const std::vector<Ray> rays = test::random_rays(scene.bounds, 3000, 21);
    std::vector<Hit> reference(rays.size());
    for (size_t i = 0; i < rays.size(); ++i) brute_force_closest(scene, rays[i], reference[i]);
    RenderSettings s;
    s.width = 96;
    s.height = 60;
    s.camera = Camera::benchmark(scene.bounds);
    const Image picture = render(scene, build_bvh(scene, BvhBuildParams{}), s).image;
    for (StructureKind k : structure_kinds()) {
        AccelBuildParams p;
        p.kind = k;
        ASSERT_EQ(validate(p), "");
        const Accel a = build_accel(scene, p);
        ASSERT_FALSE(a.empty()) << structure_name(k);
        const AccelStats st = compute_accel_stats(a, p.cost());
        EXPECT_GT(st.nodes, 0u);
        EXPECT_GT(st.cost, 0.0);
        EXPECT_GT(st.memory_bytes, 0u);
        EXPECT_EQ(st.bvh.has_value(), k == StructureKind::Bvh);
        EXPECT_EQ(st.kd.has_value(), k == StructureKind::Kdtree);
        EXPECT_EQ(st.grid.has_value(), k == StructureKind::Grid);
        for (Traversal t : traversals_of(k)) {
            SCOPED_TRACE(traversal_name(t));
            for (size_t i = 0; i < rays.size(); ++i) {
                Hit h;
                intersect_closest(a, t, scene.triangles.data(), rays[i], h);
                ASSERT_EQ(h.prim, reference[i].prim) << "ray " << i;
                if (h.valid()) {
                    ASSERT_EQ(h.t, reference[i].t);
                }
                CountingObserver obs;
                ASSERT_EQ(intersect_any(a, t, scene.triangles.data(), rays[i], obs),
                          reference[i].valid());
            }
            s.traversal = t;
            EXPECT_EQ(render(scene, a, s).image.pixels, picture.pixels);
        }
    }
    // Another kind's traversal: the structure's default.
    AccelBuildParams grid;
    grid.kind = StructureKind::Grid;
    const Accel g = build_accel(scene, grid);
    s.traversal = Traversal::Stackless;
    EXPECT_EQ(render(scene, g, s).image.pixels, picture.pixels);
}

TEST(AccelDispatch, ValidateNamesTheKindsParameter) {
    AccelBuildParams p;
    p.kind = StructureKind::Grid;
    p.grid.lambda = -1.0f;
    EXPECT_NE(validate(p).find("lambda"), std::string::npos) << validate(p);
    p.kind = StructureKind::Kdtree;
    EXPECT_EQ(validate(p), "") << "the grid's parameters do not matter for a kd-tree";
    p.kd.empty_bonus = 1.5f;
    EXPECT_NE(validate(p).find("empty"), std::string::npos) << validate(p);
}
