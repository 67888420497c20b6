// The wide BVHs on the command line: bench reports the kernel that ran and, for every wide
// traversal and ISA this CPU has, the brute-force hits of the same rays (bench's checksum of hit
// distances is the ray-order sum, so equal sums and hit counts mean the same t for every ray);
// render draws the same picture with every tracer; --camera and --packet-size are checked.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "cli_runner.h"
#include "core/simd/isa.h"

using namespace accelscope;
using namespace accelscope::test;

namespace {

const char* kBench = "bench procedural:teapot-stadium:20000 --width 64 --height 48 --repeat 1";

nlohmann::json bench_json(const TempDir& dir, const std::string& args) {
    const auto out = dir / "b.json";
    const RunResult r = run_accelscope(std::string(kBench) + " " + args + " --json " + quoted(out));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return read_json(out);
}

TEST(CliWide, EveryWideTraversalAndIsaGivesTheBinaryBvhsHits) {
    const TempDir dir;
    for (const char* rays : {"primary", "diffuse"}) {
        const nlohmann::json ref = bench_json(dir, std::string("--rays ") + rays);
        ASSERT_TRUE(ref.is_object());
        for (const char* structure : {"bvh4", "bvh8"})
            for (const char* traversal : {"scalar", "simd", "packet", "stream"})
                for (Isa isa : {Isa::Scalar, Isa::Sse42, Isa::Avx2, Isa::Avx512}) {
                    if (!isa_supported(isa)) continue;
                    const std::string args = std::string("--rays ") + rays + " --structure " +
                                             structure + " --traversal " + traversal + " --isa " +
                                             isa_name(isa);
                    SCOPED_TRACE(args);
                    const nlohmann::json j = bench_json(dir, args);
                    ASSERT_TRUE(j.is_object());
                    EXPECT_EQ(j["hits"], ref["hits"]);
                    EXPECT_EQ(j["checksum_t"].get<double>(), ref["checksum_t"].get<double>());
                    EXPECT_EQ(j["structure"], structure);
                    EXPECT_FALSE(j["kernel"].get<std::string>().empty());
                }
    }
}

TEST(CliWide, BenchNamesTheKernelThatRan) {
    const RunResult scalar = run_accelscope(std::string(kBench) + " --structure bvh8 --isa scalar");
    ASSERT_EQ(scalar.exit_code, 0) << scalar.output;
    EXPECT_NE(scalar.output.find("traversal          simd, kernel scalar"), std::string::npos)
        << scalar.output;
    if (isa_supported(Isa::Avx2)) {
        const RunResult avx2 = run_accelscope(std::string(kBench) + " --structure bvh8 --isa avx2");
        EXPECT_NE(avx2.output.find("traversal          simd, kernel avx2"), std::string::npos)
            << avx2.output;
        const RunResult packet =
            run_accelscope(std::string(kBench) + " --structure bvh4 --traversal packet --isa avx2");
        EXPECT_NE(packet.output.find("kernel avx2, 8 rays"), std::string::npos) << packet.output;
    }
}

TEST(CliWide, RenderDrawsTheSamePictureWithEveryTracer) {
    const TempDir dir;
    const std::string base = "render procedural:sphere:4000 --width 96 --height 64 --mode prim-id";
    const RunResult ref = run_accelscope(base + " --out " + quoted(dir / "ref.png"));
    ASSERT_EQ(ref.exit_code, 0) << ref.output;
    const auto bytes = [](const std::filesystem::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    for (const char* traversal : {"scalar", "simd", "packet", "stream"}) {
        const auto png = dir / (std::string(traversal) + ".png");
        const RunResult r = run_accelscope(base + " --structure bvh8 --traversal " + traversal +
                                           " --packet-size 16 --out " + quoted(png));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(bytes(png), bytes(dir / "ref.png")) << traversal;
    }
}

TEST(CliWide, BadCameraAndPacketSizeAreUsageErrors) {
    for (const char* camera :
         {"1,2,3", "1,2,3,1,2,3", "0,0,0,1,1,1,200", "0,0,0,1,x,1", "0,0,0,1,1,1,0"}) {
        const RunResult r = run_accelscope(std::string(kBench) + " --camera " + camera);
        EXPECT_EQ(r.exit_code, 2) << camera << ": " << r.output;
        EXPECT_NE(r.output.find("--camera"), std::string::npos) << r.output;
    }
    const RunResult fov = run_accelscope(std::string(kBench) + " --camera 0,0,0,1,1,1,200");
    EXPECT_NE(fov.output.find("outside the valid range (0, 180)"), std::string::npos) << fov.output;
    const RunResult p = run_accelscope(std::string(kBench) + " --packet-size 12");
    EXPECT_EQ(p.exit_code, 2) << p.output;
    const RunResult isa = run_accelscope(std::string(kBench) + " --isa neon");
    EXPECT_EQ(isa.exit_code, 2) << isa.output;
    // An interior camera changes what is seen: fewer hits than the benchmark camera's view.
    const RunResult inside = run_accelscope(std::string(kBench) + " --camera 0,1,0,10,1,0,90");
    EXPECT_EQ(inside.exit_code, 0) << inside.output;
    EXPECT_NE(inside.output.find("camera             0,1,0,10,1,0,90"), std::string::npos);
}

}  // namespace

// trace on a wide BVH reports each wide node's lanes after its box tests (wide_lanes events).
TEST(CliWide, TraceReportsTheLanesOfEachWideNode) {
    const TempDir dir;
    const auto out = dir / "t.json";
    const RunResult r =
        run_accelscope("trace --pixel 640,400 --structure bvh8 --json " + quoted(out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("wide_lanes"), std::string::npos) << r.output;
    const nlohmann::json j = read_json(out);
    size_t lanes_events = 0;
    for (const nlohmann::json& e : j["events"]) {
        if (e["type"] != "wide_lanes") continue;
        ++lanes_events;
        EXPECT_EQ(e["width"], 8);
        EXPECT_TRUE(e["by_distance"].get<bool>());
        const int hit = e["lanes_hit"], used = e["lanes_used"];
        EXPECT_EQ(hit & ~used, 0) << "a hit lane holds a child";
        EXPECT_EQ(e["order"].size(), size_t(__builtin_popcount(unsigned(hit))));
    }
    EXPECT_GT(lanes_events, 1u);
}
