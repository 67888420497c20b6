// The ray-plane diagram's geometry (core/stepper/ray_plane.h, issue 19): the plane holds the ray
// and the camera's up vector (turned about the ray by the angle); a box's cross-section equals an
// independent clipping (Sutherland-Hodgman: a large square of the plane clipped by the box's six
// half-spaces) on random boxes, rays and angles, and analytic cases come out exact.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>
#include <random>

#include "core/stepper/ray_plane.h"

using namespace accelscope;

namespace {

// The polygon (3D) clipped to the half-space where x[axis] <= bound (keep_below) or >= bound.
std::vector<glm::dvec3> clip(const std::vector<glm::dvec3>& poly, int axis, double bound,
                             bool keep_below) {
    std::vector<glm::dvec3> out;
    const auto inside = [&](const glm::dvec3& p) {
        return keep_below ? p[axis] <= bound : p[axis] >= bound;
    };
    for (size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec3 &a = poly[i], &b = poly[(i + 1) % poly.size()];
        const bool ia = inside(a), ib = inside(b);
        if (ia) out.push_back(a);
        if (ia != ib) out.push_back(a + (b - a) * ((bound - a[axis]) / (b[axis] - a[axis])));
    }
    return out;
}

std::vector<glm::vec2> reference_section(const RayPlane& p, const Aabb& box, double half) {
    std::vector<glm::dvec3> poly;
    for (const glm::dvec2 q : {glm::dvec2(-half, -half), glm::dvec2(half, -half),
                               glm::dvec2(half, half), glm::dvec2(-half, half)})
        poly.push_back(glm::dvec3(p.origin) + q.x * glm::dvec3(p.u) + q.y * glm::dvec3(p.v));
    for (int a = 0; a < 3 && !poly.empty(); ++a) {
        poly = clip(poly, a, box.max[a], true);
        poly = clip(poly, a, box.min[a], false);
    }
    std::vector<glm::vec2> out;
    for (const glm::dvec3& q : poly) out.push_back(to_plane(p, glm::vec3(q)));
    return out;
}

double area(const std::vector<glm::vec2>& poly) {
    double a = 0.0;
    for (size_t i = 0; i < poly.size(); ++i) {
        const glm::vec2 &p = poly[i], &q = poly[(i + 1) % poly.size()];
        a += double(p.x) * q.y - double(q.x) * p.y;
    }
    return 0.5 * a;
}

}  // namespace

TEST(RayPlane, ThePlaneHoldsTheRayAndTheUpVector) {
    Ray r;
    r.origin = glm::vec3(1, 2, 3);
    r.dir = glm::vec3(0, 0, -2);
    const RayPlane p = make_ray_plane(r, glm::vec3(0, 1, 0), 0.0f);
    EXPECT_FLOAT_EQ(p.dir_length, 2.0f);
    EXPECT_EQ(to_plane(p, r.origin + 3.0f * r.dir), glm::vec2(6.0f, 0.0f));  // x = t |d|
    EXPECT_EQ(to_plane(p, r.origin + glm::vec3(0, 1, 0)), glm::vec2(0.0f, 1.0f));
    const RayPlane q = make_ray_plane(r, glm::vec3(0, 1, 0), glm::half_pi<float>());
    EXPECT_NEAR(glm::dot(q.v, glm::vec3(0, 1, 0)), 0.0f, 1e-6f) << "turned a quarter about the ray";
    EXPECT_NEAR(glm::dot(q.u, q.v), 0.0f, 1e-6f);
    // Up along the ray: another axis across it.
    r.dir = glm::vec3(0, 3, 0);
    const RayPlane s = make_ray_plane(r, glm::vec3(0, 1, 0), 0.0f);
    EXPECT_NEAR(glm::dot(s.u, s.v), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(s.v), 1.0f, 1e-6f);
}

TEST(RayPlane, AnalyticSections) {
    Ray r;
    r.origin = glm::vec3(-2, 0.5f, 0.5f);
    r.dir = glm::vec3(1, 0, 0);
    const RayPlane p = make_ray_plane(r, glm::vec3(0, 1, 0), 0.0f);
    // The unit cube, cut through its middle: the square x in [2, 3], y in [-0.5, 0.5].
    const std::vector<glm::vec2> sq = box_section(p, Aabb{glm::vec3(0), glm::vec3(1)});
    ASSERT_EQ(sq.size(), 4u);
    EXPECT_NEAR(area(sq), 1.0, 1e-6);
    for (const glm::vec2& v : sq) {
        EXPECT_TRUE(v.x == 2.0f || v.x == 3.0f);
        EXPECT_TRUE(v.y == -0.5f || v.y == 0.5f);
    }
    // The plane is z = 0.5: a box it misses, one whose face it holds (all of the face), a flat
    // box across it (a kd split plane: a segment) and an empty box.
    EXPECT_TRUE(box_section(p, Aabb{glm::vec3(0, 0, 1), glm::vec3(1, 1, 2)}).empty());
    const std::vector<glm::vec2> face =
        box_section(p, Aabb{glm::vec3(0, 0, 0.5f), glm::vec3(1, 1, 2)});
    EXPECT_EQ(face.size(), 4u);
    EXPECT_NEAR(area(face), 1.0, 1e-6);
    const std::vector<glm::vec2> split =
        box_section(p, Aabb{glm::vec3(0.25f, 0, 0), glm::vec3(0.25f, 1, 1)});
    ASSERT_EQ(split.size(), 2u);
    EXPECT_EQ(split[0].x, 2.25f);
    EXPECT_NEAR(std::abs(split[0].y - split[1].y), 1.0f, 1e-6f);
    EXPECT_TRUE(box_section(p, Aabb{glm::vec3(0, 0, 0.6f), glm::vec3(1, 1, 0.4f)}).empty())
        << "an empty box";
    // A cube cut through a body diagonal plane: a hexagon is possible for a tilted plane.
    Ray d;
    d.origin = glm::vec3(0.5f);
    d.dir = glm::vec3(1, -1, 0);
    const RayPlane h = make_ray_plane(d, glm::vec3(1, 1, -2), 0.0f);
    const std::vector<glm::vec2> hex = box_section(h, Aabb{glm::vec3(0), glm::vec3(1)});
    EXPECT_EQ(hex.size(), 6u);
    EXPECT_NEAR(area(hex), 3.0 * std::sqrt(3.0) / 4.0, 1e-5)
        << "the regular hexagon of side 1/sqrt 2";
}

TEST(RayPlane, SectionsEqualAnIndependentClippingOnRandomCases) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    size_t cut = 0;
    for (int i = 0; i < 3000; ++i) {
        SCOPED_TRACE(i);
        glm::vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
        if (i % 5 == 0) b[i / 5 % 3] = a[i / 5 % 3];  // flat boxes (a kd voxel's face) too
        const Aabb box{glm::min(a, b), glm::max(a, b)};
        Ray r;
        r.origin = glm::vec3(u(rng), u(rng), u(rng)) * 2.0f;
        r.dir = glm::vec3(u(rng), u(rng), u(rng));
        if (glm::length(r.dir) < 0.1f) continue;
        const RayPlane p = make_ray_plane(r, glm::vec3(u(rng), u(rng), u(rng)), 3.0f * u(rng));
        const std::vector<glm::vec2> got = box_section(p, box);
        const std::vector<glm::vec2> ref = reference_section(p, box, 20.0);
        const double ra = std::abs(area(ref));
        if (ra < 1e-7) {
            EXPECT_LT(got.empty() ? 0.0 : std::abs(area(got)), 1e-6);
            continue;
        }
        ++cut;
        ASSERT_GE(got.size(), 3u) << "reference area " << ra;
        EXPECT_GT(area(got), 0.0) << "counter-clockwise";
        EXPECT_NEAR(area(got), ra, 1e-5 + 1e-4 * ra);
        // Every vertex of one lies on a vertex of the other (the reference may repeat some).
        for (const glm::vec2& g : got) {
            float best = 1e9f;
            for (const glm::vec2& q : ref) best = std::min(best, glm::length(g - q));
            EXPECT_LT(best, 1e-4f);
        }
        for (const glm::vec2& q : ref) {
            float best = 1e9f;
            for (const glm::vec2& g : got) best = std::min(best, glm::length(g - q));
            EXPECT_LT(best, 1e-4f);
        }
    }
    EXPECT_GT(cut, 300u) << "enough cases where the plane cuts the box";
}
