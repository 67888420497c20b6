// Every file of ../shared/scenes/MANIFEST.md loads with the listed triangle count and bounds.
// glTF counts are instanced (a mesh used by k nodes counts k times).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "assets/load_scene.h"
#include "shared_scenes.h"

namespace accelscope {
namespace {

struct ManifestEntry {
    const char* path;
    size_t triangles;
    glm::vec3 min, max;
    bool conservative_bounds;  // glTF: the MANIFEST box is transformed accessor min/max corners
};

const ManifestEntry kManifest[] = {
    {"small/BoxTextured.glb", 12, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, true},
    {"small/primitives.gltf", 3636, {-2.945f, 3.36f, -2.533f}, {2.506f, 5.769f, 1.048f}, true},
    {"small/CornellBox-Original.obj", 36, {-1.02f, 0.0f, -1.04f}, {1.0f, 1.99f, 0.99f}, false},
    {"small/teapot.obj", 6320, {-3.0f, 0.0f, -2.0f}, {3.434f, 3.15f, 2.0f}, false},
    {"scanned/stanford-bunny.obj",
     69451,
     {-0.09469f, 0.03299f, -0.06187f},
     {0.06101f, 0.1873f, 0.0588f},
     false},
    {"scanned/dragon_vrip.ply",
     871414,
     {-0.1083f, 0.05273f, -0.05041f},
     {0.09657f, 0.1972f, 0.04121f},
     false},
    {"scanned/dragon_vrip_res2.ply",
     202520,
     {-0.1082f, 0.05274f, -0.05035f},
     {0.09641f, 0.1971f, 0.04114f},
     false},
    {"scanned/dragon_vrip_res3.ply",
     47794,
     {-0.1077f, 0.05277f, -0.05005f},
     {0.09598f, 0.1966f, 0.04083f},
     false},
    {"scanned/dragon_vrip_res4.ply",
     11102,
     {-0.1076f, 0.05284f, -0.04984f},
     {0.09524f, 0.1963f, 0.04083f},
     false},
    {"scanned/armadillo.off", 52000, {-63.5f, -54.2f, -57.7f}, {63.52f, 97.11f, 57.72f}, false},
    {"architectural/dabrovic-sponza/sponza.obj",
     66454,
     {-17.4f, -0.9067f, -7.799f},
     {17.42f, 15.65f, 7.801f},
     false},
    {"gltf/2CylinderEngine.glb",
     121496,
     {-373.3f, -188.3f, -140.0f},
     {371.7f, 115.3f, 135.3f},
     true},
    {"misc/pig.stl", 16848, {-0.0004f, -0.0004f, 5.0f}, {49.71f, 91.34f, 52.96f}, false},
};

class SharedScene : public ::testing::TestWithParam<ManifestEntry> {};

TEST_P(SharedScene, LoadsWithManifestCountAndBounds) {
    const ManifestEntry& e = GetParam();
    const auto path = test::shared_scene(e.path);
    ACCELSCOPE_REQUIRE_SHARED_SCENE(path);
    const auto t0 = std::chrono::steady_clock::now();
    const LoadResult r = load_scene(path.string());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(r) << r.error;
    const Scene& s = *r.scene;
    std::printf("  %s: %zu triangles (+%llu zero-area dropped) in %.3f s\n", e.path, s.size(),
                static_cast<unsigned long long>(s.stats.dropped_degenerate), seconds);
    // The MANIFEST counts the file's triangles; the Scene drops the zero-area ones (the engine
    // has 10,413 with repeated indices, the full dragon 108, Sponza 1) and counts them.
    EXPECT_EQ(s.size() + s.stats.dropped_degenerate + s.stats.dropped_nonfinite, e.triangles);
    EXPECT_EQ(s.stats.dropped_nonfinite, 0u);
    EXPECT_EQ(s.name, path.string());
    EXPECT_GT(s.stats.load_seconds, 0.0);
    EXPECT_EQ(s.mesh_id.size(), s.size());
    EXPECT_EQ(s.instance_id.size(), s.size());
    EXPECT_EQ(s.face_id.size(), s.size());
    size_t per_instance = 0;
    for (const InstanceInfo& inst : s.instances) per_instance += inst.triangle_count;
    EXPECT_EQ(per_instance, s.size());

    // The MANIFEST prints 4 significant digits: allow 0.2% of the largest extent.
    const glm::vec3 ext = e.max - e.min;
    const float tol = 2e-3f * std::max(ext.x, std::max(ext.y, ext.z));
    for (int a = 0; a < 3; ++a) {
        if (e.conservative_bounds) {
            // The true box lies inside the conservative one and fills most of it.
            EXPECT_GE(s.bounds.min[a], e.min[a] - tol) << "axis " << a;
            EXPECT_LE(s.bounds.max[a], e.max[a] + tol) << "axis " << a;
            EXPECT_GE(s.bounds.max[a] - s.bounds.min[a], 0.5f * ext[a]) << "axis " << a;
        } else {
            EXPECT_NEAR(s.bounds.min[a], e.min[a], tol) << "axis " << a;
            EXPECT_NEAR(s.bounds.max[a], e.max[a], tol) << "axis " << a;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Manifest, SharedScene, ::testing::ValuesIn(kManifest),
                         [](const ::testing::TestParamInfo<ManifestEntry>& info) {
                             std::string name = info.param.path;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

TEST(SharedSceneDetails, EngineKeepsGltfMeshIdsAndInstances) {
    const auto path = test::shared_scene("gltf/2CylinderEngine.glb");
    ACCELSCOPE_REQUIRE_SHARED_SCENE(path);
    const LoadResult r = load_scene(path.string());
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.scene->meshes.size(), 29u);
    EXPECT_EQ(r.scene->instances.size(), 67u);
    size_t unique = 0;
    for (const MeshInfo& m : r.scene->meshes) unique += m.source_faces;
    EXPECT_EQ(unique, 75730u);
}

TEST(SharedSceneDetails, CornellBoxQuadsKeepTheirFaceIds) {
    const auto path = test::shared_scene("small/CornellBox-Original.obj");
    ACCELSCOPE_REQUIRE_SHARED_SCENE(path);
    const LoadResult r = load_scene(path.string());
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.scene->meshes.at(0).source_faces, 18u);  // 18 quads, fan-split into 36
    // face_id is the original face: two triangles per quad.
    EXPECT_EQ(r.scene->face_id.front(), 0u);
    EXPECT_EQ(r.scene->face_id.back(), 17u);
}

}  // namespace
}  // namespace accelscope
