// Procedural scenes: deterministic, the promised sizes, and closed where they claim to be.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <utility>

#include "assets/load_scene.h"
#include "assets/procedural.h"

namespace accelscope {
namespace {

using Key = std::array<uint32_t, 3>;  // exact float bits of a position
Key key_of(const glm::vec3& p) {
    Key k;
    std::memcpy(k.data(), &p, sizeof(k));
    return k;
}

// Closed and consistently wound: every undirected edge (by exact vertex position) is used by
// exactly two triangles of the instance, once in each direction.
void expect_closed(const Scene& s, uint32_t instance) {
    std::map<std::pair<Key, Key>, int> directed;
    const InstanceInfo& inst = s.instances.at(instance);
    ASSERT_GT(inst.triangle_count, 0u);
    for (uint32_t t = inst.first_triangle; t < inst.first_triangle + inst.triangle_count; ++t) {
        const Triangle& tri = s.triangles[t];
        const Key k[3] = {key_of(tri.v0), key_of(tri.v1), key_of(tri.v2)};
        for (int e = 0; e < 3; ++e) ++directed[{k[e], k[(e + 1) % 3]}];
    }
    size_t open = 0, bad = 0;
    for (const auto& [edge, count] : directed) {
        const auto twin = directed.find({edge.second, edge.first});
        if (twin == directed.end())
            ++open;
        else if (count != 1 || twin->second != 1)
            ++bad;
    }
    EXPECT_EQ(open, 0u) << inst.name << ": edges used by one triangle only";
    EXPECT_EQ(bad, 0u) << inst.name << ": edges used more than twice or wound inconsistently";
}

TEST(Procedural, SphereIsClosedWithAboutNTriangles) {
    for (uint32_t n : {12u, 100u, 1000u, 20000u}) {
        const Scene s = make_sphere(n, glm::vec3(1, 2, 3), 2.0f);
        EXPECT_NEAR(double(s.size()), double(n), 0.25 * n + 12) << n;
        EXPECT_EQ(s.stats.dropped_degenerate + s.stats.dropped_nonfinite, 0u);
        expect_closed(s, 0);
        for (const Triangle& t : s.triangles) {  // on the sphere, facing outwards
            EXPECT_NEAR(glm::length(t.v0 - glm::vec3(1, 2, 3)), 2.0f, 1e-4f);
            EXPECT_GT(glm::dot(t.geometric_normal(), t.centroid() - glm::vec3(1, 2, 3)), 0.0f);
        }
    }
}

TEST(Procedural, DefaultSceneIsARoomOfClosedObjects) {
    const LoadResult r = load_scene("");
    ASSERT_TRUE(r) << r.error;
    const Scene& s = *r.scene;
    EXPECT_GE(s.size(), 20000u);
    EXPECT_LE(s.size(), 200000u);
    EXPECT_EQ(s.stats.dropped_degenerate + s.stats.dropped_nonfinite, 0u);
    EXPECT_GE(s.instances.size(), 8u);
    for (uint32_t i = 0; i < s.instances.size(); ++i) expect_closed(s, i);
    // y up: the floor is at 0 and the room is wider than it is tall.
    EXPECT_NEAR(s.bounds.min.y, -0.1f, 1e-5f);
    EXPECT_GT(s.bounds.extent().x, s.bounds.extent().y);
    // Deterministic.
    const Scene again = make_default_scene();
    ASSERT_EQ(again.size(), s.size());
    EXPECT_EQ(std::memcmp(again.triangles.data(), s.triangles.data(), s.size() * sizeof(Triangle)),
              0);
}

TEST(Procedural, SoupIsDeterministicForASeed) {
    const Scene a = make_random_soup(500, 7), b = make_random_soup(500, 7),
                c = make_random_soup(500, 8);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.triangles.data(), b.triangles.data(), a.size() * sizeof(Triangle)), 0);
    EXPECT_NE(std::memcmp(a.triangles.data(), c.triangles.data(),
                          std::min(a.size(), c.size()) * sizeof(Triangle)),
              0);
    EXPECT_EQ(a.size() + a.stats.dropped_degenerate + a.stats.dropped_nonfinite, 500u);
}

TEST(Procedural, TeapotInAStadium) {
    const LoadResult r = load_scene("procedural:teapot-stadium:20000");
    ASSERT_TRUE(r) << r.error;
    const Scene& s = *r.scene;
    ASSERT_EQ(s.instances.size(), 2u);
    const InstanceInfo& knot = s.instances[0];
    const InstanceInfo& stadium = s.instances[1];
    EXPECT_NEAR(double(knot.triangle_count), 20000.0, 2000.0);
    EXPECT_GE(stadium.triangle_count, 100u);
    EXPECT_LE(stadium.triangle_count, 1000u);
    expect_closed(s, 0);
    Aabb knot_box;
    for (uint32_t t = knot.first_triangle; t < knot.first_triangle + knot.triangle_count; ++t)
        knot_box.grow(s.triangles[t].bounds());
    const float ratio = glm::length(s.bounds.extent()) / glm::length(knot_box.extent());
    EXPECT_GT(ratio, 500.0f);
    EXPECT_LT(ratio, 2000.0f);
    EXPECT_LT(glm::length(knot_box.extent()), 4.0f);  // radius ~1
}

TEST(Procedural, SpecsLoadAndAreRegistered) {
    for (const ProceduralInfo& p : procedural_scenes()) {
        EXPECT_NE(std::strlen(p.description), 0u) << p.name;
        const std::string spec = std::string("procedural:") + p.name;
        const LoadResult r = load_scene(spec);
        ASSERT_TRUE(r) << r.error;
        EXPECT_EQ(r.scene->name, spec);
        EXPECT_GT(r.scene->size(), 0u);
        EXPECT_FALSE(r.scene->meshes.empty());
        EXPECT_FALSE(r.scene->instances.empty());
    }
    const LoadResult s = load_scene("procedural:sphere:300");
    ASSERT_TRUE(s) << s.error;
    EXPECT_NEAR(double(s.scene->size()), 300.0, 100.0);
    EXPECT_TRUE(load_scene("procedural:soup:1"));
    EXPECT_FALSE(make_procedural("nope", 0));
}

}  // namespace
}  // namespace accelscope
