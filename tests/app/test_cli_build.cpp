// `accelscope build --json`: every key is there, the tree statistics are consistent with each
// other and identical to compute_stats on the same build done in-process.
#include <gtest/gtest.h>

#include "assets/load_scene.h"
#include "cli_runner.h"
#include "core/bvh/build.h"
#include "core/bvh/bvh_stats.h"

using namespace accelscope;
using namespace accelscope::test;

namespace {

const char* kScene = "procedural:soup:5000";

void expect_consistent(const nlohmann::json& j) {
    for (const char* key : {"scene", "triangles", "builder", "params", "nodes", "leaves",
                            "depth_max", "depth_avg", "leaf_size_hist", "sah_cost", "memory_bytes",
                            "bytes_per_triangle", "build_seconds", "peak_rss_bytes"})
        ASSERT_TRUE(j.contains(key)) << key;
    for (const char* key :
         {"builder", "kt", "ki", "max_leaf", "min_leaf", "bins", "max_depth", "parallel"})
        EXPECT_TRUE(j["params"].contains(key)) << "params." << key;
    const uint64_t nodes = j["nodes"], leaves = j["leaves"], triangles = j["triangles"];
    // A binary tree with one-or-more-triangle leaves.
    EXPECT_EQ(nodes, 2 * leaves - 1);
    uint64_t hist_leaves = 0, hist_tris = 0;
    const auto hist = j["leaf_size_hist"].get<std::vector<uint64_t>>();
    for (size_t k = 0; k < hist.size(); ++k) {
        hist_leaves += hist[k];
        hist_tris += k * hist[k];
    }
    EXPECT_EQ(hist_leaves, leaves);
    EXPECT_EQ(hist_tris, triangles);
    EXPECT_LE(hist.size(), j["params"]["max_leaf"].get<size_t>() + 1);
    EXPECT_DOUBLE_EQ(j["bytes_per_triangle"].get<double>(),
                     double(j["memory_bytes"].get<uint64_t>()) / double(triangles));
    EXPECT_GE(j["build_seconds"].get<double>(), 0.0);
    EXPECT_GT(j["peak_rss_bytes"].get<uint64_t>(), 1u << 20);  // a process takes more than 1 MiB
    EXPECT_LE(j["depth_avg"].get<double>(), j["depth_max"].get<double>());
}

}  // namespace

TEST(CliBuild, EveryBuilderMatchesTheLibrary) {
    const auto loaded = load_scene(kScene);
    ASSERT_TRUE(loaded.scene) << loaded.error;
    TempDir dir;
    for (const char* name : {"median-spatial", "median-object", "sweep-sah", "binned-sah"}) {
        SCOPED_TRACE(name);
        const auto out = dir / args(name).append(".json");
        const auto r =
            run_accelscope(args("build", kScene, "--builder", name, "--json", quoted(out)));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const auto j = read_json(out);
        expect_consistent(j);
        EXPECT_EQ(j["builder"], name);
        EXPECT_EQ(j["params"]["builder"], name);
        EXPECT_EQ(j["scene"], kScene);

        BvhBuildParams p;
        p.builder = *parse_builder(name);
        const Bvh bvh = build_bvh(*loaded.scene, p);
        const BvhStats s = compute_stats(bvh, p.cost);
        EXPECT_EQ(j["triangles"].get<size_t>(), loaded.scene->size());
        EXPECT_EQ(j["nodes"].get<uint64_t>(), s.nodes);
        EXPECT_EQ(j["leaves"].get<uint64_t>(), s.leaves);
        EXPECT_EQ(j["depth_max"].get<uint32_t>(), s.depth_max);
        EXPECT_EQ(j["memory_bytes"].get<uint64_t>(), s.memory_bytes);
        EXPECT_NEAR(j["sah_cost"].get<double>(), s.sah_cost, 1e-9 * s.sah_cost);
    }
}

TEST(CliBuild, ParametersAreEchoed) {
    TempDir dir;
    const auto r =
        run_accelscope(args("build", kScene,
                            " --builder sweep-sah --kt 2 --ki 3 --max-leaf 8 --min-leaf 2 "
                            "--bins 32 --max-depth 40 --no-parallel --threads 1 --json",
                            quoted(dir / "b.json")));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = read_json(dir / "b.json");
    expect_consistent(j);
    const auto& p = j["params"];
    EXPECT_EQ(p["builder"], "sweep-sah");
    EXPECT_EQ(p["kt"].get<double>(), 2.0);
    EXPECT_EQ(p["ki"].get<double>(), 3.0);
    EXPECT_EQ(p["max_leaf"].get<int>(), 8);
    EXPECT_EQ(p["min_leaf"].get<int>(), 2);
    EXPECT_EQ(p["bins"].get<int>(), 32);
    EXPECT_EQ(p["max_depth"].get<int>(), 40);
    EXPECT_EQ(p["parallel"].get<bool>(), false);
    EXPECT_LE(j["depth_max"].get<int>(), 40);
}

TEST(CliBuild, PrintsStatisticsWithoutJson) {
    const auto r = run_accelscope(args("build", kScene));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* word : {"nodes", "SAH cost", "binned-sah", "build time"})
        EXPECT_NE(r.output.find(word), std::string::npos) << word << "\n" << r.output;
    // stderr is a pipe here, so no progress bar may appear.
    EXPECT_EQ(r.output.find('\r'), std::string::npos);
}
