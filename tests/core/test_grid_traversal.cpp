// Uniform grid traversal (3D-DDA with mailboxing) against brute force: exactly the same nearest
// hit (prim id and t) on random and primary rays over procedural and shared scenes, and on the
// edge cases of a DDA: axis-parallel rays, zero direction components, origins inside the grid
// and exactly on cell planes, rays running along cell planes, tmin/tmax limits, ties between
// triangles meeting on a cell boundary. Any hit agrees with brute_force_any. The mailbox makes
// every triangle be tested at most once per ray.
#include <gtest/gtest.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "assets/load_scene.h"
#include "assets/procedural.h"
#include "core/brute_force.h"
#include "core/grid/grid_build.h"
#include "core/grid/grid_traverse.h"
#include "ray_sampling.h"
#include "shared_scenes.h"

using namespace accelscope;

namespace {

struct Mismatch {
    std::atomic<size_t> count{0};
    size_t first = SIZE_MAX;
    std::string msg;
};

// Every ray: grid closest hit == brute force (prim and t bitwise), any hit == brute_force_any.
void expect_same_as_brute_force(const Scene& scene, const Grid& g, const std::vector<Ray>& rays,
                                const std::string& what, bool check_any = true) {
    std::vector<Hit> ref;
    brute_force_closest_batch(scene, rays, ref);
    tbb::enumerable_thread_specific<GridMailbox> mailboxes;
    std::atomic<size_t> bad{0}, bad_any{0}, hits{0};
    std::atomic<size_t> first_bad{SIZE_MAX};
    tbb::parallel_for(size_t(0), rays.size(), [&](size_t i) {
        GridMailbox& mb = mailboxes.local();
        Hit h;
        const bool found = intersect_closest_grid(g, scene.triangles.data(), rays[i], h, mb);
        if (found != ref[i].valid() || h.prim != ref[i].prim || (h.valid() && h.t != ref[i].t)) {
            if (bad++ == 0) first_bad = i;
        }
        hits += ref[i].valid();
        if (check_any) {
            const bool any = intersect_any_grid(g, scene.triangles.data(), rays[i], mb);
            if (any != brute_force_any(scene, rays[i])) ++bad_any;
        }
    });
    if (bad) {
        const size_t i = first_bad;
        GridMailbox mb;
        Hit h;
        intersect_closest_grid(g, scene.triangles.data(), rays[i], h, mb);
        ADD_FAILURE() << what << ": " << bad << " of " << rays.size() << " rays differ; first ray "
                      << i << " grid prim " << h.prim << " t " << h.t << ", brute force prim "
                      << ref[i].prim << " t " << ref[i].t;
    }
    EXPECT_EQ(bad_any.load(), 0u) << what << ": any-hit mismatches";
    if (rays.size() > 100) {
        EXPECT_GT(hits.load(), 0u) << what;
    }
}

Scene load(const std::string& spec) {
    auto r = load_scene(spec);
    EXPECT_TRUE(r.scene) << r.error;
    return r.scene ? std::move(*r.scene) : Scene{};
}

}  // namespace

TEST(GridTraversal, RandomAndPrimaryRaysOnProceduralScenes) {
    struct Case {
        const char* spec;
        size_t rays;  // at lambda 4; a quarter at the other densities
    };
    for (const Case& c :
         {Case{"procedural:soup:3000", 20000}, Case{"procedural:teapot-stadium:20000", 12000},
          Case{"procedural:sphere:5000", 20000}, Case{"procedural:default", 3000}}) {
        const char* spec = c.spec;
        const Scene s = load(spec);
        for (float lambda : {0.5f, 4.0f, 20.0f}) {
            GridBuildParams p;
            p.lambda = lambda;
            const Grid g = build_grid(s, p);
            const size_t n = lambda == 4.0f ? c.rays : c.rays / 4;
            expect_same_as_brute_force(s, g, test::random_rays(s.bounds, n, 11),
                                       std::string(spec) + " random");
            expect_same_as_brute_force(s, g, test::camera_rays(s.bounds, 64, 40),
                                       std::string(spec) + " primary");
        }
    }
}

TEST(GridTraversal, NonExactOverlapGivesTheSameHits) {
    const Scene s = load("procedural:teapot-stadium:10000");
    GridBuildParams p;
    p.exact_overlap = false;
    expect_same_as_brute_force(s, build_grid(s, p), test::random_rays(s.bounds, 10000, 3), "loose");
}

struct SharedCase {
    const char* path;
    size_t rays;
};

class GridSharedScenes : public ::testing::TestWithParam<SharedCase> {};

TEST_P(GridSharedScenes, SameAsBruteForce) {
    const auto path = test::shared_scene(GetParam().path);
    ACCELSCOPE_REQUIRE_SHARED_SCENE(path);
    const Scene s = load(path.string());
    const Grid g = build_grid(s, {});
    expect_same_as_brute_force(s, g, test::random_rays(s.bounds, GetParam().rays, 7), "random",
                               false);
    expect_same_as_brute_force(s, g, test::camera_rays(s.bounds, 48, 30), "primary", false);
}

INSTANTIATE_TEST_SUITE_P(Shared, GridSharedScenes,
                         ::testing::Values(SharedCase{"scanned/stanford-bunny.obj", 8000},
                                           SharedCase{"architectural/dabrovic-sponza/sponza.obj",
                                                      8000},
                                           SharedCase{"small/primitives.gltf", 20000},
                                           SharedCase{"small/teapot.obj", 10000}),
                         [](const auto& info) {
                             std::string n = info.param.path;
                             n = n.substr(n.find_last_of('/') + 1);
                             for (char& c : n)
                                 if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

TEST(GridTraversal, AxisParallelRaysAndZeroDirectionComponents) {
    const Scene s = load("procedural:teapot-stadium:10000");
    const Grid g = build_grid(s, {});
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-0.1f, 1.1f);
    std::uniform_real_distribution<float> sdir(-1.0f, 1.0f);
    const glm::vec3 lo = s.bounds.min, ext = s.bounds.extent();
    std::vector<Ray> rays;
    for (int i = 0; i < 6000; ++i) {
        Ray r;
        r.origin = lo + glm::vec3(u(rng), u(rng), u(rng)) * ext;
        glm::vec3 d(sdir(rng), sdir(rng), sdir(rng));
        const int mode = i % 4;
        if (mode == 0) {  // exactly along an axis, either sign, -0 in the others
            const int a = (i / 4) % 3;
            d = glm::vec3(-0.0f);
            d[a] = (i / 12) % 2 ? 1.0f : -1.0f;
        } else if (mode == 1) {  // one zero component
            d[(i / 4) % 3] = (i / 12) % 2 ? 0.0f : -0.0f;
        } else if (mode == 2) {  // two zero components, non-unit
            const int a = (i / 4) % 3;
            const float keep = d[a];
            d = glm::vec3(0.0f);
            d[a] = keep == 0.0f ? 1.0f : keep * 3.0f;
        }
        r.dir = d;
        rays.push_back(r);
    }
    expect_same_as_brute_force(s, g, rays, "axis-parallel");
}

TEST(GridTraversal, OriginsOnCellPlanesAndRaysAlongThem) {
    // A triangle soup whose vertices snap to the grid planes, so triangles lie in and end on
    // planes.
    Scene s;
    std::mt19937 rng(9);
    std::uniform_int_distribution<int> k(0, 16);
    for (int i = 0; i < 3000; ++i) {
        auto v = [&] { return glm::vec3(k(rng), k(rng), k(rng)) * (1.0f / 16.0f); };
        glm::vec3 a = v(), b = v(), c = v();
        if (i % 3 == 0) b.z = c.z = a.z;  // axis-plane triangle
        s.add_triangle(a, b, c, 0, 0, uint32_t(i));
    }
    GridBuildParams p;
    p.lambda = 4.0f;
    const Grid g = build_grid(s, p);
    ASSERT_GT(g.res.x, 4u);
    std::uniform_int_distribution<uint32_t> cx(0, g.res.x), cy(0, g.res.y), cz(0, g.res.z);
    std::uniform_real_distribution<float> sdir(-1.0f, 1.0f);
    std::vector<Ray> rays;
    for (int i = 0; i < 20000; ++i) {
        Ray r;
        // Origin exactly on planes of the grid (corners, edges, faces of cells).
        r.origin = {g.plane(0, cx(rng)), g.plane(1, cy(rng)), g.plane(2, cz(rng))};
        glm::vec3 d(sdir(rng), sdir(rng), sdir(rng));
        if (i % 3 == 0) d[i % 2] = 0.0f;                       // runs along a cell plane
        if (i % 5 == 0) d = glm::vec3(0.0f), d[i % 3] = 1.0f;  // along a cell edge line
        if (i % 7 == 0) {  // from outside through a corner point of the grid
            const glm::vec3 target = r.origin;
            r.origin = target - 3.0f * glm::vec3(1.0f, 1.0f, 1.0f) * (i % 2 ? 1.0f : -1.0f);
            d = target - r.origin;
        }
        if (d == glm::vec3(0.0f)) d = {0, 0, 1};
        r.dir = d;
        rays.push_back(r);
    }
    expect_same_as_brute_force(s, g, rays, "cell planes");
}

TEST(GridTraversal, TminTmaxLimitsAndEarlierHits) {
    const Scene s = load("procedural:sphere:4000");
    const Grid g = build_grid(s, {});
    auto rays = test::random_rays(s.bounds, 8000, 5);
    std::vector<Hit> full;
    brute_force_closest_batch(s, rays, full);
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(0.0f, 1.5f);
    for (size_t i = 0; i < rays.size(); ++i) {
        const float t = full[i].valid() ? full[i].t : 3.0f;
        switch (i % 4) {
            case 0:
                rays[i].tmax = t * u(rng);
                break;  // often cuts the hit away
            case 1:
                rays[i].tmax = t;
                break;  // exactly at the hit
            case 2:
                rays[i].tmin = t * u(rng);
                break;  // skips nearer hits
            case 3:
                rays[i].tmin = t * 0.5f;
                rays[i].tmax = t * 1.2f;
                break;
        }
    }
    expect_same_as_brute_force(s, g, rays, "limits");
    // A hit passed in is kept unless beaten.
    GridMailbox mb;
    for (size_t i = 0; i < 200; ++i) {
        if (!full[i].valid()) continue;
        Ray r = test::random_rays(s.bounds, 200, 5)[i];
        Hit h = full[i];
        EXPECT_FALSE(intersect_closest_grid(g, s.triangles.data(), r, h, mb));
        EXPECT_EQ(h.prim, full[i].prim);
    }
}

TEST(GridTraversal, TiesOnCellBoundariesKeepTheSmallerId) {
    // Pairs of coplanar and edge-sharing triangles whose shared points lie on grid planes, listed
    // with the larger-id triangle in the nearer cell; duplicates with several ids.
    Scene s;
    uint32_t id = 0;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j) {
            const float x = float(i) / 8.0f, y = float(j) / 8.0f, z = float((i + j) % 8) / 8.0f;
            const float h = 1.0f / 8.0f;
            // Two triangles sharing the edge x = x + h (a plane of the 8-cell grid below).
            s.add_triangle({x + h, y, z}, {x + h, y + h, z}, {x + 2 * h, y, z}, 0, 0, id++);
            s.add_triangle({x + h, y, z}, {x + h, y + h, z}, {x, y + h, z}, 0, 0, id++);
            // A duplicate of the first (tie at every point).
            s.add_triangle({x + h, y, z}, {x + h, y + h, z}, {x + 2 * h, y, z}, 0, 0, id++);
        }
    GridBuildParams p;
    p.lambda = 3.0f;
    const Grid g = build_grid(s, p);
    std::vector<Ray> rays;
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 20000; ++i) {
        Ray r;
        // Aim at points of the shared edges, from above or below, from random directions.
        const float x = float(1 + (i % 8)) / 8.0f, y = u(rng);
        const glm::vec3 target(x, y, u(rng));
        r.origin = target + glm::vec3(u(rng) - 0.5f, u(rng) - 0.5f, i % 2 ? 2.0f : -2.0f);
        r.dir = target - r.origin;
        rays.push_back(r);
    }
    expect_same_as_brute_force(s, g, rays, "ties");
}

TEST(GridTraversal, PrimitivesGltfCoplanarCubesRaysAlongFaces) {
    const auto path = test::shared_scene("small/primitives.gltf");
    ACCELSCOPE_REQUIRE_SHARED_SCENE(path);
    const Scene s = load(path.string());
    for (float lambda : {1.0f, 4.0f, 30.0f}) {
        GridBuildParams p;
        p.lambda = lambda;
        const Grid g = build_grid(s, p);
        // Rays through vertices of the scene (edges, corners of coplanar faces).
        std::vector<Ray> rays;
        std::mt19937 rng(8);
        std::uniform_int_distribution<size_t> pick(0, s.size() - 1);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        for (int i = 0; i < 5000; ++i) {
            const Triangle& t = s.triangles[pick(rng)];
            const glm::vec3 target =
                i % 3 == 0 ? t.v0 : (i % 3 == 1 ? 0.5f * (t.v0 + t.v1) : t.centroid());
            Ray r;
            glm::vec3 d(u(rng), u(rng), u(rng));
            if (i % 4 == 0) d[i % 3] = 0.0f;
            if (d == glm::vec3(0.0f)) d = {1, 0, 0};
            r.origin = target - 10.0f * d;
            r.dir = d;
            rays.push_back(r);
        }
        expect_same_as_brute_force(s, g, rays, "primitives.gltf vertices");
    }
}

// Records what a traversal does, for the mailbox and event checks.
struct Recorder : NullObserver {
    static constexpr bool kEnabled = true;
    std::vector<uint32_t> tested, cells;
    std::vector<float> t_in;
    int box_tests = 0, leaves = 0, intervals = 0;
    void box_test(uint32_t n, float, float, bool) {
        EXPECT_EQ(n, kGridBoundsNode);
        ++box_tests;
    }
    void node_enter(uint32_t c, VisitState st) {
        EXPECT_EQ(st, VisitState::FromParent);
        cells.push_back(c);
    }
    void interval_change(float a, float b) {
        ++intervals;
        t_in.push_back(a);
        (void)b;
    }
    void leaf_visit(uint32_t) { ++leaves; }
    void prim_test(uint32_t p, bool, float) { tested.push_back(p); }
};

TEST(GridTraversal, MailboxTestsEachTriangleOnceAndEventsAreConsistent) {
    const Scene s = load("procedural:teapot-stadium:10000");
    GridBuildParams p;
    p.lambda = 8.0f;  // fine cells: big stadium triangles are referenced by many
    const Grid g = build_grid(s, p);
    const auto rays = test::random_rays(s.bounds, 3000, 13);
    GridMailbox mb;
    uint64_t tests = 0, refs_visited = 0;
    for (const Ray& r : rays) {
        Recorder rec;
        Hit h;
        intersect_closest_grid(g, s.triangles.data(), r, h, mb, rec);
        const std::set<uint32_t> distinct(rec.tested.begin(), rec.tested.end());
        ASSERT_EQ(distinct.size(), rec.tested.size()) << "a triangle was tested twice";
        std::set<uint32_t> referenced;
        for (uint32_t c : rec.cells) {
            for (uint32_t k = g.cell_start[c]; k < g.cell_start[c + 1]; ++k)
                referenced.insert(g.refs[k]);
            refs_visited += g.cell_ref_count(c);
        }
        ASSERT_EQ(distinct, referenced) << "every reference of a visited cell is tested";
        EXPECT_EQ(rec.box_tests, 1);
        EXPECT_EQ(size_t(rec.intervals), rec.cells.size());
        EXPECT_LE(size_t(rec.leaves), rec.cells.size());
        for (size_t k = 1; k < rec.t_in.size(); ++k) ASSERT_LE(rec.t_in[k - 1], rec.t_in[k]);
        const std::set<uint32_t> cells(rec.cells.begin(), rec.cells.end());
        ASSERT_EQ(cells.size(), rec.cells.size()) << "a cell was visited twice";
        // CountingObserver agrees.
        CountingObserver co;
        Hit h2;
        intersect_closest_grid(g, s.triangles.data(), r, h2, mb, co);
        EXPECT_EQ(co.prim_tests, rec.tested.size());
        EXPECT_EQ(co.steps, rec.cells.size());
        EXPECT_LE(co.prim_tests, distinct.size());
        tests += co.prim_tests;
    }
    // Without the mailbox the same walk would have tested every reference of every visited cell.
    EXPECT_LT(tests, refs_visited);
}

TEST(GridTraversal, EmptyGridAndMisses) {
    Grid empty;
    GridMailbox mb;
    Hit h;
    Ray r;
    EXPECT_FALSE(intersect_closest_grid(empty, nullptr, r, h, mb));
    EXPECT_FALSE(intersect_any_grid(empty, nullptr, r, mb));
    const Scene s = load("procedural:sphere:500");
    const Grid g = build_grid(s, {});
    r.origin = {5, 5, 5};
    r.dir = {1, 0, 0};
    EXPECT_FALSE(intersect_closest_grid(g, s.triangles.data(), r, h, mb));
    EXPECT_FALSE(h.valid());
}
