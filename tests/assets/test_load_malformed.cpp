// Broken input becomes an error value naming the file, never a crash or an escaping exception.
#include <gtest/gtest.h>

#include "asset_test_files.h"
#include "assets/load_scene.h"

namespace accelscope {
namespace {

using test::GltfBuilder;
using test::ScratchDir;

// Loads `path`, expects failure with a message that names the file and contains `what`.
void expect_error(const std::string& path, const std::string& what) {
    const LoadResult r = load_scene(path);
    ASSERT_FALSE(r) << path << " loaded, but should fail with '" << what << "'";
    EXPECT_NE(r.error.find(path), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(what), std::string::npos) << "expected '" << what << "' in: " << r.error;
}

GltfBuilder one_triangle(std::vector<uint16_t> idx = {0, 1, 2}) {
    GltfBuilder b;
    b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    b.add_indices(idx);
    return b;
}

const std::string kNodes = "[{\"mesh\":0}]";

TEST(LoadMalformed, MissingFile) {
    ScratchDir d;
    expect_error((d.root() / "nope.obj").string(), "not found");
    expect_error((d.root() / "nope.glb").string(), "not found");
}

TEST(LoadMalformed, UnknownExtension) {
    ScratchDir d;
    expect_error(d.write("points.xyz", "1 2 3\n"), "unknown file extension '.xyz'");
    expect_error(d.write("noext", "x"), "no file extension");
}

TEST(LoadMalformed, EmptyFiles) {
    ScratchDir d;
    for (const char* name : {"e.obj", "e.ply", "e.off", "e.stl", "e.gltf", "e.glb"})
        expect_error(d.write(name, ""), "empty file");
}

TEST(LoadMalformed, TruncatedGlb) {
    ScratchDir d;
    const std::string glb = one_triangle().glb(test::one_primitive_mesh(0, 1), kNodes);
    ASSERT_TRUE(load_scene(d.write("whole.glb", glb))) << "the untruncated file must load";
    for (size_t keep : {size_t(6), size_t(20), glb.size() / 2, glb.size() - 8})
        expect_error(d.write("cut" + std::to_string(keep) + ".glb", glb.substr(0, keep)),
                     "invalid glTF binary");
}

TEST(LoadMalformed, InvalidJson) {
    ScratchDir d;
    expect_error(d.write("bad.gltf", "{ \"asset\": { \"version\": \"2.0\" }, nodes: [ }"),
                 "invalid glTF");
    expect_error(d.write("garbage.glb", std::string(100, 'x')), "invalid glTF");
}

TEST(LoadMalformed, BufferUriOutsideTheModelFolder) {
    ScratchDir d;
    GltfBuilder b = one_triangle();
    {  // the file exists: the refusal must not depend on it being missing
        std::ofstream(d.root() / "outside.bin", std::ios::binary) << b.buffer;
    }
    const std::string mesh = test::one_primitive_mesh(0, 1);
    expect_error(d.write("up.gltf", b.json(mesh, kNodes, "[{\"nodes\":[0]}]", "../outside.bin")),
                 "'../outside.bin' points outside");
    const std::string abs = (d.root() / "outside.bin").string();
    expect_error(d.write("abs.gltf", b.json(mesh, kNodes, "[{\"nodes\":[0]}]", abs)),
                 "'" + abs + "' points outside");
    expect_error(
        d.write("sneaky.gltf", b.json(mesh, kNodes, "[{\"nodes\":[0]}]", "sub/../../outside.bin")),
        "points outside");
    // tinygltf percent-decodes uris before opening them: the check sees the decoded one.
    expect_error(
        d.write("encoded.gltf", b.json(mesh, kNodes, "[{\"nodes\":[0]}]", "%2E%2E/outside.bin")),
        "'../outside.bin' points outside");
}

TEST(LoadMalformed, ExternalBufferMissing) {
    ScratchDir d;
    GltfBuilder b = one_triangle();
    expect_error(d.write("m.gltf", b.json(test::one_primitive_mesh(0, 1), kNodes,
                                          "[{\"nodes\":[0]}]", "gone.bin")),
                 "gone.bin");
}

TEST(LoadMalformed, GltfIndexOutOfRange) {
    ScratchDir d;
    GltfBuilder b = one_triangle({0, 1, 7});
    expect_error(d.write("oor.gltf", b.json(test::one_primitive_mesh(0, 1), kNodes)),
                 "mesh 0 'm' primitive 0: index 7 out of range (3 vertices)");
}

TEST(LoadMalformed, GltfAccessorPastItsBuffer) {
    ScratchDir d;
    GltfBuilder b;
    b.add_accessor(b.add_view(test::bytes_of(std::vector<float>(9, 0.5f))), 5126, "VEC3", 30);
    expect_error(d.write("long.gltf", b.json(test::one_primitive_mesh(0, -1), kNodes)),
                 "exceeds bufferView");
    GltfBuilder c = one_triangle();
    c.add_accessor(0, 5126, "VEC3", 3, 4);  // shifted by 4 bytes: the last element overruns
    expect_error(d.write("shift.gltf", c.json(test::one_primitive_mesh(2, 1), kNodes)),
                 "exceeds bufferView");
}

TEST(LoadMalformed, GltfIntegerPositions) {
    ScratchDir d;
    GltfBuilder b;
    b.add_accessor(b.add_view(test::bytes_of(std::vector<uint16_t>{0, 0, 0, 1, 0, 0, 0, 1, 0})),
                   5123, "VEC3", 3);
    expect_error(d.write("quant.gltf", b.json(test::one_primitive_mesh(0, -1), kNodes)),
                 "must be FLOAT VEC3");
}

TEST(LoadMalformed, GltfBadNodeReferences) {
    ScratchDir d;
    GltfBuilder b = one_triangle();
    const std::string mesh = test::one_primitive_mesh(0, 1);
    // tinygltf or our traversal may catch these; either way an error naming the file.
    const LoadResult cyc = load_scene(
        d.write("cycle.gltf", b.json(mesh, "[{\"mesh\":0,\"children\":[1]},{\"children\":[0]}]")));
    EXPECT_FALSE(cyc);
    EXPECT_NE(cyc.error.find("cycle.gltf"), std::string::npos) << cyc.error;
    const LoadResult missing = load_scene(d.write("badmesh.gltf", b.json(mesh, "[{\"mesh\":5}]")));
    EXPECT_FALSE(missing);
    EXPECT_NE(missing.error.find("badmesh.gltf"), std::string::npos) << missing.error;
}

TEST(LoadMalformed, ObjFaceIndexOutOfRange) {
    ScratchDir d;
    expect_error(d.write("oor.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n"),
                 "line 5: face index 9 out of range (3 vertices)");
    expect_error(d.write("rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"),
                 "relative face index -4 out of range");
    expect_error(d.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "face index 0");
}

TEST(LoadMalformed, OffAndPlyIndexOutOfRange) {
    ScratchDir d;
    expect_error(d.write("oor.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                 "face index 3 out of range (3 vertices)");
    expect_error(d.write("oor.ply",
                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nelement face 1\n"
                         "property list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"),
                 "face index 5 out of range (3 vertices)");
}

TEST(LoadMalformed, TruncatedAsciiFiles) {
    ScratchDir d;
    expect_error(d.write("t.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n"), "truncated");
    expect_error(d.write("t.ply",
                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nelement face 1\n"
                         "property list uchar int vertex_indices\nend_header\n0 0 0\n"),
                 "truncated");
    expect_error(d.write("h.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "end_header");
}

TEST(LoadMalformed, PlyHeadersOpenMeshWouldLoopOn) {
    // OpenMesh 9 spins forever on an unknown property type; the header check must stop it first.
    ScratchDir d;
    const std::string body = "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    const std::string head =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1\n";
    expect_error(d.write("type.ply", head + "property list uchar integer vertex_indices\n" + body),
                 "malformed property line");
    expect_error(d.write("fmt.ply", "ply\nformat utf8 1.0\n" + body), "unknown PLY format");
    expect_error(d.write("key.ply", head + "propertee list uchar int vertex_indices\n" + body),
                 "unknown PLY header line");
    ASSERT_TRUE(
        load_scene(d.write("ok.ply", head + "property list uchar int vertex_indices\n" + body)));
}

TEST(LoadMalformed, BinaryStlWithWrongSize) {
    ScratchDir d;
    std::string stl(80, ' ');
    const uint32_t n = 3;
    stl += std::string(reinterpret_cast<const char*>(&n), 4);
    stl += std::string(50 * 2, '\0');  // two triangles instead of three
    expect_error(d.write("short.stl", stl), "binary STL size mismatch");
    expect_error(d.write("tiny.stl", "abc"), "too short for a binary STL");
}

TEST(LoadMalformed, ZeroTriangles) {
    ScratchDir d;
    expect_error(d.write("verts.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no triangles");
    expect_error(d.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), "no triangles");
    expect_error(d.write("garbage.obj", "this is not an obj file\n"), "no triangles");
    expect_error(d.write("nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no triangles");
    expect_error(d.write("solid.stl", "solid empty\nendsolid empty\n"), "no triangles");
    GltfBuilder b;
    b.add_positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    expect_error(d.write("points.gltf", b.json(test::one_primitive_mesh(0, -1, 0), kNodes)),
                 "no triangles");
    expect_error(d.write("nomesh.gltf", b.json(test::one_primitive_mesh(0, -1), "[{}]")),
                 "no triangles");
}

TEST(LoadMalformed, ProceduralSpecs) {
    auto expect_spec_error = [](const std::string& spec, const std::string& what) {
        const LoadResult r = load_scene(spec);
        ASSERT_FALSE(r) << spec;
        EXPECT_NE(r.error.find(spec), std::string::npos) << r.error;
        EXPECT_NE(r.error.find(what), std::string::npos) << r.error;
    };
    expect_spec_error("procedural:nosuch", "unknown procedural scene 'nosuch'");
    expect_spec_error("procedural:sphere:abc", "not a number; N must be an integer in [1, ");
    expect_spec_error("procedural:sphere:0", "out of range; N must be an integer in [1, ");
    expect_spec_error("procedural:soup:99999999999", "out of range");
    expect_spec_error("procedural:soup:-5", "not a number");
    expect_spec_error("procedural:soup:", "not a number");
    expect_spec_error("procedural:default:3", "takes no N");
}

}  // namespace
}  // namespace accelscope
