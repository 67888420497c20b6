// Small valid files written by the tests: each loader feature on a case whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "asset_test_files.h"
#include "assets/load_scene.h"

namespace accelscope {
namespace {

using test::GltfBuilder;
using test::ScratchDir;

Scene load_ok(const std::string& path) {
    LoadResult r = load_scene(path);
    EXPECT_TRUE(r) << r.error;
    return r ? std::move(*r.scene) : Scene{};
}

void expect_vec(const glm::vec3& got, const glm::vec3& want) {
    EXPECT_NEAR(got.x, want.x, 1e-5f);
    EXPECT_NEAR(got.y, want.y, 1e-5f);
    EXPECT_NEAR(got.z, want.z, 1e-5f);
}

const std::string kNodes = "[{\"mesh\":0}]";

TEST(LoadSmallFiles, BinaryPly) {
    ScratchDir d;
    // A unit square as one quad and a triangle, binary little endian, with an extra vertex
    // property the loader must skip.
    std::string ply =
        "ply\nformat binary_little_endian 1.0\ncomment written by test\nelement vertex 5\n"
        "property float x\nproperty float y\nproperty float z\nproperty float confidence\n"
        "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
    const std::vector<float> v = {0, 0, 0, 1, 1, 0, 0, 1, 1, 1, 0, 1, 0, 1, 0, 1, 2, 0, 0, 1};
    ply += test::bytes_of(v);
    auto face = [&](std::vector<int32_t> idx) {
        ply += char(idx.size());
        ply += test::bytes_of(idx);
    };
    face({0, 1, 2, 3});
    face({1, 4, 2});
    const Scene s = load_ok(d.write("quad.ply", ply));
    ASSERT_EQ(s.size(), 3u);  // quad -> 2 triangles by fan, + 1
    EXPECT_EQ(s.face_id, (std::vector<uint32_t>{0, 0, 1}));
    EXPECT_EQ(s.meshes.at(0).source_faces, 2u);
    expect_vec(s.bounds.min, {0, 0, 0});
    expect_vec(s.bounds.max, {2, 1, 0});
}

TEST(LoadSmallFiles, AsciiStlWithUppercaseExtension) {
    ScratchDir d;
    const std::string stl =
        "solid two\n"
        " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
        "  endloop\n endfacet\n"
        " facet normal 0 0 1\n  outer loop\n   vertex 1 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n"
        "  endloop\n endfacet\n"
        "endsolid two\n";
    const Scene s = load_ok(d.write("two.STL", stl));
    EXPECT_EQ(s.size(), 2u);
    expect_vec(s.bounds.max, {1, 1, 0});
}

TEST(LoadSmallFiles, BinaryStlAndOff) {
    ScratchDir d;
    std::string stl(80, ' ');
    const uint32_t n = 1;
    stl += std::string(reinterpret_cast<const char*>(&n), 4);
    const std::vector<float> tri = {0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 0};  // normal, 3 vertices
    stl += test::bytes_of(tri) + std::string(2, '\0');
    const Scene s = load_ok(d.write("one.stl", stl));
    EXPECT_EQ(s.size(), 1u);
    expect_vec(s.bounds.max, {2, 3, 0});
    // OFF with a comment and no edge count (OpenMesh alone misreads both), and plain.
    const Scene off = load_ok(
        d.write("sq.off", "OFF\n# a square\n4 1\n0 0 0\n1 0 0 # x\n\n1 1 0\n0 1 0\n4 0 1 2 3\n"));
    EXPECT_EQ(off.size(), 2u);
    expect_vec(off.bounds.max, {1, 1, 0});
    const Scene plain = load_ok(d.write("p.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
    EXPECT_EQ(plain.size(), 1u);
}

TEST(LoadSmallFiles, GltfHierarchyReusesOneMesh) {
    ScratchDir d;
    GltfBuilder b;
    b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    b.add_indices(std::vector<uint16_t>{0, 1, 2});
    // Parent: translate by (10, 0, 0); child: scale 2 and a matrix-free TRS. Both show mesh 0.
    const std::string nodes =
        "[{\"name\":\"parent\",\"mesh\":0,\"translation\":[10,0,0],\"children\":[1]},"
        "{\"name\":\"child\",\"mesh\":0,\"scale\":[2,2,2],\"rotation\":[0,0,0.7071068,0.7071068]}]";
    const Scene s = load_ok(d.write("tree.gltf", b.json(test::one_primitive_mesh(0, 1), nodes)));
    ASSERT_EQ(s.size(), 2u);
    ASSERT_EQ(s.instances.size(), 2u);
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.instances[0].name, "parent");
    EXPECT_EQ(s.instances[1].name, "child");
    EXPECT_EQ(s.mesh_id, (std::vector<uint32_t>{0, 0}));
    EXPECT_EQ(s.instance_id, (std::vector<uint32_t>{0, 1}));
    EXPECT_EQ(s.face_id, (std::vector<uint32_t>{0, 0}));  // same face of the same mesh
    expect_vec(s.triangles[0].v1, {11, 0, 0});
    // Child world = T(10) * R(90 deg about z) * S(2): (1,0,0) -> (0,2,0) -> (10,2,0).
    expect_vec(s.triangles[1].v1, {10, 2, 0});
    expect_vec(s.triangles[1].v2, {8, 0, 0});
}

TEST(LoadSmallFiles, GltfMatrixNodeAndGlb) {
    ScratchDir d;
    GltfBuilder b;
    b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    b.add_indices(std::vector<uint32_t>{0, 1, 2});
    // Column-major: translation (1, 2, 3) in the last column.
    const std::string nodes = "[{\"mesh\":0,\"matrix\":[1,0,0,0, 0,1,0,0, 0,0,1,0, 1,2,3,1]}]";
    const Scene s = load_ok(d.write("m.glb", b.glb(test::one_primitive_mesh(0, 1), nodes)));
    ASSERT_EQ(s.size(), 1u);
    expect_vec(s.triangles[0].v0, {1, 2, 3});
    expect_vec(s.instances[0].transform[3], {1, 2, 3});
}

TEST(LoadSmallFiles, GltfExternalBuffer) {
    ScratchDir d;
    GltfBuilder b;
    b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    d.write("tri.bin", b.buffer);
    const Scene s = load_ok(d.write("ext.gltf", b.json(test::one_primitive_mesh(0, -1), kNodes,
                                                       "[{\"nodes\":[0]}]", "tri.bin")));
    EXPECT_EQ(s.size(), 1u);
}

TEST(LoadSmallFiles, GltfTriangleStripAndFan) {
    ScratchDir d;
    GltfBuilder b;
    // A strip over 5 vertices zig-zagging along x: 3 triangles, alternating winding restored.
    b.add_positions({0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0});
    b.add_indices(std::vector<uint8_t>{0, 1, 2, 3, 4});
    const Scene strip =
        load_ok(d.write("strip.gltf", b.json(test::one_primitive_mesh(0, 1, 5), kNodes)));
    ASSERT_EQ(strip.size(), 3u);
    for (const Triangle& t : strip.triangles)  // all the same orientation: normal -z
        EXPECT_LT(t.geometric_normal().z, 0.0f);
    EXPECT_EQ(strip.face_id, (std::vector<uint32_t>{0, 1, 2}));
    const Scene fan =
        load_ok(d.write("fan.gltf", b.json(test::one_primitive_mesh(0, 1, 6), kNodes)));
    EXPECT_EQ(fan.size(), 3u);
}

TEST(LoadSmallFiles, GltfNonIndexedU8AndStride) {
    ScratchDir d;
    {
        GltfBuilder b;
        b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5, 6, 5, 5, 5, 6, 5});
        const Scene s =
            load_ok(d.write("flat.gltf", b.json(test::one_primitive_mesh(0, -1), kNodes)));
        ASSERT_EQ(s.size(), 2u);
        expect_vec(s.triangles[1].v2, {5, 6, 5});
    }
    {
        // Interleaved position + 4-byte padding (stride 16), u8 indices, accessor byteOffset.
        GltfBuilder b;
        const std::vector<float> inter = {9, 9, 9, 0, 0, 0, 1, 0, 0, 1, 0, 0};
        const int view = b.add_view(test::bytes_of(inter), 16);
        b.add_accessor(view, 5126, "VEC3", 3, 0);
        b.add_indices(std::vector<uint8_t>{1, 2, 0});
        const Scene s =
            load_ok(d.write("stride.gltf", b.json(test::one_primitive_mesh(0, 1), kNodes)));
        ASSERT_EQ(s.size(), 1u);
        expect_vec(s.triangles[0].v0, {0, 0, 1});
        expect_vec(s.triangles[0].v1, {0, 1, 0});
        expect_vec(s.triangles[0].v2, {9, 9, 9});
    }
}

TEST(LoadSmallFiles, GltfPointsAndLinesAreSkippedWithAWarning) {
    ScratchDir d;
    GltfBuilder b;
    b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::string mesh =
        "[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"mode\":1},"
        "{\"attributes\":{\"POSITION\":0},\"mode\":4}]}]";
    const Scene s = load_ok(d.write("mixed.gltf", b.json(mesh, kNodes)));
    EXPECT_EQ(s.size(), 1u);
    ASSERT_FALSE(s.stats.warnings.empty());
    EXPECT_NE(s.stats.warnings[0].find("skipped"), std::string::npos) << s.stats.warnings[0];
}

TEST(LoadSmallFiles, GltfSparsePositions) {
    ScratchDir d;
    GltfBuilder b;
    b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int idx_view = b.add_view(test::bytes_of(std::vector<uint8_t>{2}));
    const int val_view = b.add_view(test::bytes_of(std::vector<float>{0, 4, 0}));
    b.accessors +=
        ",{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\","
        "\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" +
        std::to_string(idx_view) +
        ",\"componentType\":5121},\"values\":{\"bufferView\":" + std::to_string(val_view) + "}}}";
    const Scene s =
        load_ok(d.write("sparse.gltf", b.json(test::one_primitive_mesh(1, -1), kNodes)));
    ASSERT_EQ(s.size(), 1u);
    expect_vec(s.triangles[0].v2, {0, 4, 0});
}

TEST(LoadSmallFiles, DroppedTrianglesAreCounted) {
    ScratchDir d;
    GltfBuilder b;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    // One good triangle, one of zero area (collinear), one with a NaN vertex.
    b.add_positions(
        {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 0, 0, 0, nan, 0, 0, 0, 0, 1});
    const Scene s = load_ok(d.write("drops.gltf", b.json(test::one_primitive_mesh(0, -1), kNodes)));
    EXPECT_EQ(s.size(), 1u);
    EXPECT_EQ(s.stats.dropped_degenerate, 1u);
    EXPECT_EQ(s.stats.dropped_nonfinite, 1u);
    EXPECT_EQ(s.meshes.at(0).source_faces, 3u);
    // And the same in an OBJ: a collinear face is dropped, the others kept with their face ids.
    const Scene obj = load_ok(d.write(
        "drops.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 3 5\n"));
    EXPECT_EQ(obj.size(), 2u);
    EXPECT_EQ(obj.stats.dropped_degenerate, 1u);
    EXPECT_EQ(obj.face_id, (std::vector<uint32_t>{0, 2}));
}

TEST(LoadSmallFiles, NameAndLoadTimeAreSet) {
    ScratchDir d;
    const std::string path = d.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const Scene s = load_ok(path);
    EXPECT_EQ(s.name, path);
    EXPECT_GT(s.stats.load_seconds, 0.0);
}

}  // namespace
}  // namespace accelscope
