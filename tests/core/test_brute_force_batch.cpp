// brute_force_closest_batch (SIMD, chunked, parallel) against brute_force_closest ray by ray:
// the same prim and bit for bit the same t, u, v, on the cases where a vectorised watertight test
// could drift from the scalar one: exact-zero edge functions (rays through vertices and edges,
// axis-parallel rays), rays in a triangle's plane, coplanar ties, and tmin / tmax clipping.
// Every case runs through each SIMD kernel (SSE2, and AVX2 where the CPU has it).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <random>

#include "assets/procedural.h"
#include "core/brute_force.h"
#include "ray_sampling.h"

using namespace accelscope;
using detail::BruteForceIsa;

namespace {

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

struct Tally {
    size_t hits = 0;
    size_t on_edge = 0;  // hits with a barycentric of exactly 0: the edge / vertex cases
};

// Compares every ray; returns how many hit, so callers can check the case is not vacuous.
Tally expect_batch_equals_per_ray(const Scene& scene, const std::vector<Ray>& rays) {
    std::vector<Hit> expected(rays.size());
    Tally tally;
    for (size_t i = 0; i < rays.size(); ++i) {
        Hit h;
        if (brute_force_closest(scene, rays[i], h)) {
            expected[i] = h;
            ++tally.hits;
            tally.on_edge += h.u == 0.0f || h.v == 0.0f || h.u + h.v == 1.0f;
        } else {
            expected[i] = Hit{};  // the batch reports a miss as Hit{} (t = inf)
        }
    }
    std::vector<BruteForceIsa> isas = {BruteForceIsa::Auto, BruteForceIsa::Sse2};
    if (detail::brute_force_has_avx2()) isas.push_back(BruteForceIsa::Avx2);
    for (const BruteForceIsa isa : isas) {
        SCOPED_TRACE(isa == BruteForceIsa::Sse2   ? "sse2"
                     : isa == BruteForceIsa::Avx2 ? "avx2"
                                                  : "auto");
        std::vector<Hit> batch;
        detail::brute_force_closest_batch(scene, rays, batch, isa);
        EXPECT_EQ(batch.size(), rays.size());
        size_t wrong = 0;
        for (size_t i = 0; i < rays.size() && wrong < 10; ++i) {
            const Hit& e = expected[i];
            const Hit& b = batch[i];
            if (e.prim != b.prim || bits(e.t) != bits(b.t) || bits(e.u) != bits(b.u) ||
                bits(e.v) != bits(b.v)) {
                ++wrong;
                ADD_FAILURE() << "ray " << i << ": expected prim " << e.prim << " t " << e.t
                              << " u " << e.u << " v " << e.v << ", batch prim " << b.prim << " t "
                              << b.t << " u " << b.u << " v " << b.v;
            }
        }
    }
    // The public entry point is the Auto path.
    std::vector<Hit> pub;
    brute_force_closest_batch(scene, rays, pub);
    for (size_t i = 0; i < rays.size(); ++i) {
        if (pub[i].prim != expected[i].prim || bits(pub[i].t) != bits(expected[i].t)) {
            ADD_FAILURE() << "public entry point, ray " << i;
            break;
        }
    }
    return tally;
}

Ray make_ray(glm::vec3 origin, glm::vec3 dir, float tmin = 0.0f,
             float tmax = std::numeric_limits<float>::infinity()) {
    Ray r;
    r.origin = origin;
    r.dir = dir;
    r.tmin = tmin;
    r.tmax = tmax;
    return r;
}

// Rays from inside and outside a closed sphere exactly at every vertex and edge midpoint, and
// rays starting on the vertices themselves: edge functions of exactly 0 happen there.
std::vector<Ray> sphere_rays(const Scene& sphere, glm::vec3 center) {
    std::vector<Ray> rays = test::random_rays(sphere.bounds, 2000, 3);
    const glm::vec3 origins[] = {center, center + glm::vec3(0.1f, -0.2f, 0.05f),
                                 center + glm::vec3(3.0f, 0.0f, 0.0f),
                                 center + glm::vec3(0.0f, -2.5f, 1.0f)};
    for (const Triangle& t : sphere.triangles) {
        for (const glm::vec3& target :
             {t.v0, t.v1, t.v2, 0.5f * (t.v0 + t.v1), 0.5f * (t.v1 + t.v2), 0.5f * (t.v2 + t.v0)})
            for (const glm::vec3& o : origins) rays.push_back(make_ray(o, target - o));
        rays.push_back(make_ray(t.v0, center - t.v0));  // starts on a vertex, t = 0 hit
        rays.push_back(make_ray(t.v1, t.v1 - center, -1.0f, 1.0f));  // also backwards (tmin < 0)
    }
    return rays;
}

// Unit squares (two triangles each) with integer corners on the planes z = 0, 1, 2: rays along
// the axes through integer and half-integer points cross vertices and edges exactly.
Scene grid_scene() {
    Scene s;
    uint32_t face = 0;
    for (int z = 0; z < 3; ++z)
        for (int y = -3; y < 3; ++y)
            for (int x = -3; x < 3; ++x) {
                const glm::vec3 p{float(x), float(y), float(z)};
                const glm::vec3 ex(1, 0, 0), ey(0, 1, 0);
                if ((x + y + z) % 2 == 0) {
                    s.add_triangle(p, p + ex, p + ex + ey, 0, 0, face++);
                    s.add_triangle(p, p + ex + ey, p + ey, 0, 0, face++);
                } else {  // the other diagonal, and the opposite winding
                    s.add_triangle(p + ex, p, p + ey, 0, 0, face++);
                    s.add_triangle(p + ex, p + ey, p + ex + ey, 0, 0, face++);
                }
            }
    // A vertical wall at x = 0.5 so rays along x have something to hit too.
    for (int z = 0; z < 2; ++z)
        for (int y = -3; y < 3; ++y) {
            const glm::vec3 p(0.5f, float(y), float(z));
            s.add_triangle(p, p + glm::vec3(0, 1, 0), p + glm::vec3(0, 1, 1), 0, 0, face++);
            s.add_triangle(p, p + glm::vec3(0, 1, 1), p + glm::vec3(0, 0, 1), 0, 0, face++);
        }
    return s;
}

}  // namespace

TEST(BruteForceBatch, RandomSoup) {
    // 3001 triangles: several 1024-triangle chunks and a partly padded last 8-triangle block.
    const Scene soup = make_random_soup(3001, 7);
    const auto rays = test::random_rays(soup.bounds, 4000, 11);
    const Tally t = expect_batch_equals_per_ray(soup, rays);
    EXPECT_GT(t.hits, 1000u);
}

TEST(BruteForceBatch, ClosedSphereVerticesAndEdges) {
    for (const glm::vec3 center : {glm::vec3(0.0f), glm::vec3(1000.5f, -20.25f, 3.0f)}) {
        const Scene sphere = make_sphere(1200, center, 1.0f);
        ASSERT_GT(sphere.size(), 1000u);
        const Tally t = expect_batch_equals_per_ray(sphere, sphere_rays(sphere, center));
        EXPECT_GT(t.hits, 10000u);
    }
}

TEST(BruteForceBatch, AxisParallelRaysAndZeroDirectionComponents) {
    const Scene grid = grid_scene();
    std::vector<Ray> rays;
    const glm::vec3 dirs[] = {{0, 0, 1},  {0, 0, -1}, {1, 0, 0},  {-1, 0, 0},
                              {0, 1, 0},  {0, -1, 0}, {1, 1, 0},  {1, 0, 1},
                              {0, -1, 1}, {1, 1, 1},  {-1, 2, 1}, {0.5f, 0, -2}};
    for (int iy = -8; iy <= 8; ++iy)
        for (int ix = -8; ix <= 8; ++ix)
            for (int iz = -2; iz <= 6; ++iz) {
                // Half-integer steps: through corners, edge midpoints and square centres.
                const glm::vec3 p(0.5f * float(ix), 0.5f * float(iy), 0.5f * float(iz));
                for (const glm::vec3& d : dirs) rays.push_back(make_ray(p - 4.0f * d, d));
            }
    const Tally t = expect_batch_equals_per_ray(grid, rays);
    EXPECT_GT(t.hits, 10000u);
    EXPECT_GT(t.on_edge, 1000u);  // the exact-zero edge function path really is exercised
}

TEST(BruteForceBatch, CoplanarOverlapsTieOnPrimitiveId) {
    // Copies and overlapping triangles in the same planes, with the copies far apart in the
    // triangle order (different SIMD blocks and chunks) and the higher id sometimes first in a
    // block.
    Scene s;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<Triangle> base;
    for (int i = 0; i < 300; ++i) {
        const float z = float(i % 5);  // five shared planes
        base.push_back({{u(rng), u(rng), z}, {u(rng), u(rng), z}, {u(rng), u(rng), z}});
    }
    uint32_t face = 0;
    for (int copy = 0; copy < 5; ++copy)
        for (size_t i = 0; i < base.size(); ++i) {
            const Triangle& t = base[(i * 7 + size_t(copy) * 131) % base.size()];
            if (copy % 2 == 0)
                s.add_triangle(t.v0, t.v1, t.v2, 0, 0, face++);
            else
                s.add_triangle(t.v1, t.v0, t.v2, 0, 0, face++);  // flipped: the det < 0 side
        }
    ASSERT_GT(s.size(), 1024u);
    std::vector<Ray> rays;
    std::uniform_real_distribution<float> p(-1.0f, 1.0f);
    for (int i = 0; i < 3000; ++i) {
        const glm::vec3 target(p(rng), p(rng), float(i % 5));
        const glm::vec3 origin(p(rng) * 3.0f, p(rng) * 3.0f, i % 2 ? -3.0f : 8.0f);
        rays.push_back(make_ray(origin, target - origin));
    }
    const Tally t = expect_batch_equals_per_ray(s, rays);
    EXPECT_GT(t.hits, 1000u);
}

TEST(BruteForceBatch, RaysInATrianglePlane) {
    // Rays lying in the grid planes: det = 0 (and 0 / 0 edge functions) for every triangle there.
    const Scene grid = grid_scene();
    std::vector<Ray> rays;
    for (int iz = 0; iz <= 2; ++iz)
        for (int iy = -6; iy <= 6; ++iy)
            for (const glm::vec3 d :
                 {glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 0.25f, 0)})
                rays.push_back(make_ray(glm::vec3(-5.0f, 0.5f * float(iy), float(iz)), d));
    expect_batch_equals_per_ray(grid, rays);
}

TEST(BruteForceBatch, TminAndFiniteTmax) {
    const Scene sphere = make_sphere(2000, glm::vec3(0.0f), 1.0f);
    auto rays = test::random_rays(sphere.bounds, 4000, 21);
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (size_t i = 0; i < rays.size(); ++i) {
        Ray& r = rays[i];
        switch (i % 8) {
            case 0:
                r.tmin = u01(rng);
                break;
            case 1:
                r.tmax = 0.2f + 2.0f * u01(rng);
                break;
            case 2:
                r.tmin = u01(rng);
                r.tmax = r.tmin + u01(rng);
                break;
            case 3:
                r.tmin = r.tmax = u01(rng);
                break;  // an empty-but-closed interval
            case 4:
                r.tmin = -inf;
                break;
            case 5:
                r.tmax = 0.0f;
                break;
            case 6:
                r.tmax = nan;
                break;  // brute_force_closest then keeps t = inf
            default:
                break;
        }
    }
    // Rays from the vertices with tmin just around 0 and tmax just around the other side.
    for (size_t i = 0; i < sphere.size(); i += 3) {
        const Triangle& t = sphere.triangles[i];
        rays.push_back(make_ray(t.v0, -t.v0, 0.0f, 2.0f));
        rays.push_back(make_ray(t.v0, -t.v0, 1e-7f, 1.99999f));
        rays.push_back(make_ray(-t.v1, t.v1, 2.0f, inf));  // starts outside, tmin at the far vertex
    }
    const Tally t = expect_batch_equals_per_ray(sphere, rays);
    EXPECT_GT(t.hits, 1000u);
}

TEST(BruteForceBatch, EmptyInputs) {
    const Scene empty;
    std::vector<Hit> hits(3);
    brute_force_closest_batch(empty, {make_ray({0, 0, 0}, {0, 0, 1})}, hits);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_FALSE(hits[0].valid());
    EXPECT_EQ(hits[0].t, std::numeric_limits<float>::infinity());
    brute_force_closest_batch(make_sphere(100), {}, hits);
    EXPECT_TRUE(hits.empty());
}
