// `--structure bvh|kdtree|grid` and `--traversal` in `bench`, `render` and `trace`: every structure
// and traversal finds the same hits (bench checksum, trace hit), JSON names the structure and its
// own statistics, and a traversal of another structure is a usage error naming the valid ones.
#include <gtest/gtest.h>

#include "cli_runner.h"

using namespace accelscope::test;

namespace {

nlohmann::json bench_json(const TempDir& dir, const std::string& args) {
    const auto out = dir / "bench.json";
    const RunResult r =
        run_accelscope("bench procedural:soup:3000 --width 64 --height 40 --repeat 1 --threads 1 " +
                       args + " --json " + quoted(out));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.exit_code == 0 ? read_json(out) : nlohmann::json();
}

}  // namespace

TEST(CliStructures, BenchGivesTheSameHitsWithEveryStructureAndTraversal) {
    TempDir dir;
    const nlohmann::json bvh = bench_json(dir, "");
    ASSERT_FALSE(bvh.is_null());
    EXPECT_EQ(bvh["structure"], "bvh");
    ASSERT_GT(bvh["hits"].get<uint64_t>(), 0u);
    for (const char* args :
         {"--structure kdtree", "--structure kdtree --traversal sequential",
          "--structure kdtree --traversal restart", "--structure kdtree --traversal push-down",
          "--structure kdtree --traversal ropes", "--structure grid", "--traversal stackless",
          "--structure grid --rays diffuse", "--rays diffuse"}) {
        SCOPED_TRACE(args);
        const nlohmann::json j = bench_json(dir, args);
        ASSERT_FALSE(j.is_null());
        if (std::string(args).find("diffuse") != std::string::npos) {
            // Diffuse rays are the same rays whatever the structure.
            static nlohmann::json first;
            if (first.is_null()) first = j;
            EXPECT_EQ(j["checksum_t"], first["checksum_t"]);
            continue;
        }
        EXPECT_EQ(j["hits"], bvh["hits"]);
        EXPECT_EQ(j["checksum_t"], bvh["checksum_t"]);
    }
    const nlohmann::json kd = bench_json(dir, "--structure kdtree");
    EXPECT_EQ(kd["structure"], "kdtree");
    EXPECT_EQ(kd["traversal"], "recursive");
    EXPECT_TRUE(kd["stats"].contains("duplicated_refs"));
    EXPECT_TRUE(kd["stats"].contains("empty_leaves"));
    EXPECT_GT(kd["stats"]["ropes_bytes"].get<uint64_t>(), 0u);
    EXPECT_EQ(kd["params"]["structure"], "kdtree");
    const nlohmann::json grid = bench_json(dir, "--structure grid --lambda 2");
    EXPECT_EQ(grid["traversal"], "dda");
    EXPECT_EQ(grid["params"]["lambda"], 2.0);
    EXPECT_EQ(grid["stats"]["resolution"].size(), 3u);
    EXPECT_GT(grid["stats"]["sah_cost"].get<double>(), 0.0);
}

TEST(CliStructures, RenderAndTraceWithKdTreeAndGrid) {
    TempDir dir;
    const RunResult kd = run_accelscope(
        "render procedural:sphere --structure kdtree --traversal ropes --width 64 "
        "--height 40 --out " +
        quoted(dir / "kd.png"));
    ASSERT_EQ(kd.exit_code, 0) << kd.output;
    EXPECT_NE(kd.output.find("structure  kdtree"), std::string::npos) << kd.output;
    EXPECT_NE(kd.output.find("ropes traversal"), std::string::npos) << kd.output;
    const RunResult bvh = run_accelscope("trace --pixel 640,400 --json " + quoted(dir / "b.json"));
    const RunResult grid =
        run_accelscope("trace --pixel 640,400 --structure grid --json " + quoted(dir / "g.json"));
    const RunResult rec =
        run_accelscope("trace --pixel 640,400 --structure kdtree --json " + quoted(dir / "k.json"));
    ASSERT_EQ(bvh.exit_code, 0) << bvh.output;
    ASSERT_EQ(grid.exit_code, 0) << grid.output;
    ASSERT_EQ(rec.exit_code, 0) << rec.output;
    const nlohmann::json b = read_json(dir / "b.json"), g = read_json(dir / "g.json"),
                         k = read_json(dir / "k.json");
    EXPECT_EQ(g["summary"]["prim"], b["summary"]["prim"]);
    EXPECT_EQ(k["summary"]["prim"], b["summary"]["prim"]);
    EXPECT_EQ(g["structure"], "grid");
    // The kd-tree's TA_B^rec reports its entry/exit cases.
    bool has_case = false;
    for (const auto& e : k["events"]) has_case |= e["type"] == "kd_case" && e.contains("case");
    EXPECT_TRUE(has_case);
}

TEST(CliStructures, TraversalOfAnotherStructureIsAUsageError) {
    const RunResult r =
        run_accelscope("bench procedural:soup:100 --structure grid --traversal stackless");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("stackless is a bvh traversal; the grid has dda"), std::string::npos)
        << r.output;
    const RunResult k =
        run_accelscope("render procedural:soup:100 --structure kdtree --traversal dda --out x.png");
    EXPECT_EQ(k.exit_code, 2) << k.output;
    const RunResult ropes =
        run_accelscope("trace --pixel 1,1 --structure kdtree --no-ropes --traversal ropes");
    EXPECT_EQ(ropes.exit_code, 2) << ropes.output;
    const RunResult lambda =
        run_accelscope("bench procedural:soup:100 --structure grid --lambda 0");
    EXPECT_EQ(lambda.exit_code, 2) << lambda.output;
    EXPECT_NE(lambda.output.find("lambda"), std::string::npos) << lambda.output;
    const RunResult unknown = run_accelscope("bench --structure octree");
    EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
}

TEST(CliStructures, BuildReportsEveryKindWithTheSameKeys) {
    TempDir dir;
    for (const char* kind : {"bvh", "kdtree", "grid"}) {
        SCOPED_TRACE(kind);
        const auto out = dir / (std::string(kind) + ".json");
        const RunResult r =
            run_accelscope(std::string("build procedural:sphere:2000 --structure ") + kind +
                           " --json " + quoted(out));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const nlohmann::json j = read_json(out);
        for (const char* key :
             {"nodes", "leaves", "depth_max", "sah_cost", "memory_bytes", "build_seconds"})
            EXPECT_TRUE(j.contains(key)) << key;
        EXPECT_GT(j["sah_cost"].get<double>(), 0.0);
        if (std::string(kind) != "bvh") {
            EXPECT_EQ(j["structure"], kind);
        }
    }
    const nlohmann::json kd = read_json(dir / "kdtree.json");
    const uint64_t tris = kd["triangles"].get<uint64_t>();
    EXPECT_GE(kd["references"].get<uint64_t>(), tris);
    EXPECT_EQ(kd["duplicated_refs"].get<uint64_t>() + tris, kd["references"].get<uint64_t>());
    const nlohmann::json grid = read_json(dir / "grid.json");
    EXPECT_EQ(grid["cells"].get<uint64_t>(), grid["nodes"].get<uint64_t>());
    const RunResult bad =
        run_accelscope("build procedural:sphere:200 --structure kdtree --empty-bonus 1");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("empty"), std::string::npos) << bad.output;
}
