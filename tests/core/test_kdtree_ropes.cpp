// Ropes (kd_ropes.h) checked geometrically, independently of how they were built: for every leaf
// and face, kInvalidId exactly when the face lies on the scene boundary; otherwise the target's
// voxel contains the face's outside neighbourhood (points just outside the face, at its centre
// and near its corners) and is the smallest such node (a leaf, or an inner node whose plane cuts
// the face).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "assets/load_scene.h"
#include "assets/procedural.h"
#include "core/kdtree/kd_build.h"
#include "core/kdtree/kd_ropes.h"
#include "core/kdtree/kd_stats.h"
#include "shared_scenes.h"

using namespace accelscope;

namespace {

void check_ropes(const KdTree& t) {
    ASSERT_TRUE(t.has_ropes());
    ASSERT_EQ(t.ropes.size(), t.nodes.size());
    const std::vector<Aabb> vox = kd_voxels(t);
    ASSERT_EQ(t.voxels.size(), vox.size());
    size_t wrong_voxel = 0, wrong_boundary = 0, not_covering = 0, not_smallest = 0, inner_rope = 0;
    for (uint32_t i = 0; i < t.nodes.size(); ++i) {
        wrong_voxel += !(t.voxels[i].min == vox[i].min && t.voxels[i].max == vox[i].max);
        if (!t.nodes[i].is_leaf()) {
            for (uint32_t r : t.ropes[i]) inner_rope += r != kInvalidId;
            continue;
        }
        const Aabb& b = vox[i];
        for (int f = 0; f < 6; ++f) {
            const int a = f >> 1;
            const bool max_side = f & 1;
            const float x = max_side ? b.max[a] : b.min[a];
            const bool boundary = x == (max_side ? t.bounds.max[a] : t.bounds.min[a]);
            const uint32_t r = t.ropes[i][f];
            if (boundary || r == kInvalidId) {
                wrong_boundary += boundary != (r == kInvalidId);
                continue;
            }
            const Aabb& rb = vox[r];
            // The face's neighbourhood: centre and near-corner points just outside the face.
            const float out = std::nextafter(x, max_side ? std::numeric_limits<float>::infinity()
                                                         : -std::numeric_limits<float>::infinity());
            const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
            bool covers = true;
            for (float u : {0.5f, 0.001f, 0.999f})
                for (float v : {0.5f, 0.001f, 0.999f}) {
                    glm::vec3 p;
                    p[a] = out;
                    p[b1] = b.min[b1] + u * (b.max[b1] - b.min[b1]);
                    p[b2] = b.min[b2] + v * (b.max[b2] - b.min[b2]);
                    covers = covers && rb.contains(p);
                }
            // The target must hold the whole face rectangle and touch the face's plane.
            covers = covers && rb.min[b1] <= b.min[b1] && rb.max[b1] >= b.max[b1] &&
                     rb.min[b2] <= b.min[b2] && rb.max[b2] >= b.max[b2] &&
                     (max_side ? rb.min[a] == x : rb.max[a] == x);
            not_covering += !covers;
            if (!t.nodes[r].is_leaf()) {
                // Smallest: the target's plane cuts the face (otherwise a child would cover it).
                const int sa = int(t.nodes[r].axis());
                const float s = t.nodes[r].split();
                not_smallest += !(sa != a && s > b.min[sa] && s < b.max[sa]);
            }
        }
    }
    EXPECT_EQ(wrong_voxel, 0u);
    EXPECT_EQ(inner_rope, 0u) << "inner nodes hold no ropes";
    EXPECT_EQ(wrong_boundary, 0u) << "kInvalidId exactly on the scene boundary";
    EXPECT_EQ(not_covering, 0u);
    EXPECT_EQ(not_smallest, 0u);
}

}  // namespace

TEST(KdRopes, GeometricCheckOnProceduralScenes) {
    for (const char* spec : {"procedural:soup:5000", "procedural:sphere:8000",
                             "procedural:teapot-stadium:5000", "procedural:default"}) {
        SCOPED_TRACE(spec);
        LoadResult lr = load_scene(spec);
        ASSERT_TRUE(lr) << lr.error;
        check_ropes(build_kdtree(*lr.scene, KdBuildParams{}));
    }
}

TEST(KdRopes, GeometricCheckOnSharedScenes) {
    for (const char* rel : {"small/primitives.gltf", "architectural/dabrovic-sponza/sponza.obj"}) {
        SCOPED_TRACE(rel);
        const auto path = test::shared_scene(rel);
        ACCELSCOPE_REQUIRE_SHARED_SCENE(path);
        LoadResult lr = load_scene(path.string());
        ASSERT_TRUE(lr) << lr.error;
        check_ropes(build_kdtree(*lr.scene, KdBuildParams{}));
    }
}

TEST(KdRopes, BuiltOnRequestOnly) {
    const Scene scene = make_random_soup(500, 3);
    KdBuildParams p;
    p.ropes = false;
    KdTree t = build_kdtree(scene, p);
    EXPECT_FALSE(t.has_ropes());
    EXPECT_EQ(t.ropes_bytes(), 0u);
    EXPECT_EQ(t.memory_bytes(), t.nodes_bytes());
    build_ropes(t);
    check_ropes(t);
    EXPECT_EQ(t.ropes_bytes(), t.nodes.size() * (6 * sizeof(uint32_t) + sizeof(Aabb)));
}

// A hand-made tree: root split x = 0, its right child split y = 0. The left leaf's +x face is
// cut by the y plane, so its rope is the right child (inner); the right leaves' -x ropes are the
// left leaf, their y ropes each other.
TEST(KdRopes, HandMadeTree) {
    KdTree t;
    t.bounds = Aabb{glm::vec3(-1), glm::vec3(1)};
    t.nodes = {KdNode::make_inner(0, 0.0f, 2), KdNode::make_leaf(0, 0),
               KdNode::make_inner(1, 0.0f, 4), KdNode::make_leaf(0, 0), KdNode::make_leaf(0, 0)};
    build_ropes(t);
    const uint32_t X = kInvalidId;
    EXPECT_EQ(t.ropes[1], (std::array<uint32_t, 6>{X, 2, X, X, X, X}));
    EXPECT_EQ(t.ropes[3], (std::array<uint32_t, 6>{1, X, X, 4, X, X}));
    EXPECT_EQ(t.ropes[4], (std::array<uint32_t, 6>{1, X, 3, X, X, X}));
    check_ropes(t);
}
