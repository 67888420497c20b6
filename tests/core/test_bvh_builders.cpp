#include "assets/procedural.h"
#include "core/brute_force.h"
#include "core/bvh/build.h"
#include "core/bvh/bvh_stats.h"
#include "core/bvh/traverse_stack.h"

#include <gtest/gtest.h>

#include <random>

using namespace accelscope;

TEST(BvhBuilders, SoupMatchesBruteForce) {
    const Scene scene = make_random_soup(2000, 7);
    for (BvhBuilder b : {BvhBuilder::MedianSpatial, BvhBuilder::MedianObject, BvhBuilder::SweepSah,
                         BvhBuilder::BinnedSah}) {
        BvhBuildParams p;
        p.builder = b;
        const Bvh bvh = build_bvh(scene, p);
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> u(-0.5f, 1.5f);
        int mismatches = 0, hits = 0;
        for (int i = 0; i < 2000; ++i) {
            Ray r;
            r.origin = {u(rng), u(rng), u(rng)};
            r.dir = glm::vec3(u(rng), u(rng), u(rng)) - r.origin;
            Hit a, c;
            brute_force_closest(scene, r, a);
            intersect_closest(bvh, scene.triangles.data(), r, c);
            hits += a.valid();
            mismatches += a.prim != c.prim;
        }
        EXPECT_EQ(mismatches, 0) << builder_name(b);
        EXPECT_GT(hits, 100);
    }
}
