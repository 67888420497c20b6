// `accelscope build --json`: every key is there, the tree statistics are consistent with each
// other and identical to compute_stats on the same build done in-process.
#include <gtest/gtest.h>

#include "assets/load_scene.h"
#include "cli_runner.h"
#include "core/bvh/build/build.h"
#include "core/bvh/build/gpu_bvh_backend.h"
#include "core/bvh/stats/bvh_stats.h"
#include "render/gpu_bvh_builders.h"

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
    register_gpu_bvh_builders();  // the library builds gpu-lbvh here as the program does
    for (const BuilderRow& row : bvh_builders()) {
        const char* name = row.name;
        SCOPED_TRACE(name);
        if (row.gpu && !gpu_builder_problem(row.id).empty()) {
            std::cout << "skipped " << name << ": " << gpu_builder_problem(row.id) << "\n";
            continue;
        }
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

namespace {

void expect_pass_log(const nlohmann::json& j) {
    ASSERT_TRUE(j.contains("insertion_log"));
    const auto& log = j["insertion_log"];
    for (const char* key : {"initial_seconds", "optimise_seconds", "insertions", "conflicts",
                            "updates", "reverted", "passes"})
        EXPECT_TRUE(log.contains(key)) << key;
    ASSERT_TRUE(log["passes"].is_array());
    ASSERT_FALSE(log["passes"].empty());
    for (const auto& pass : log["passes"]) {
        for (const char* key : {"pass", "cost_before", "cost_after", "nodes_updated", "seconds"})
            ASSERT_TRUE(pass.contains(key)) << key;
        EXPECT_GE(pass["seconds"].get<double>(), 0.0);
        EXPECT_LE(pass["cost_after"].get<double>(), pass["cost_before"].get<double>() * 1.0000001);
    }
}

}  // namespace

TEST(CliBuild, InsertionOptReportsPassesAndEchoesParameters) {
    TempDir dir;
    const auto r = run_accelscope(
        args("build", kScene,
             "--builder insertion-opt --from median-spatial --measure sum --batch 0.02 "
             "--passes 4 --threads 1 --json",
             quoted(dir / "o.json")));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* word : {"insertion-opt", "initial build", "median-spatial", "passes"})
        EXPECT_NE(r.output.find(word), std::string::npos) << word << "\n" << r.output;
    const auto j = read_json(dir / "o.json");
    expect_consistent(j);
    expect_pass_log(j);
    const auto& ins = j["params"]["insertion"];
    EXPECT_EQ(ins["from"], "median-spatial");
    EXPECT_EQ(ins["measure"], "sum");
    EXPECT_DOUBLE_EQ(ins["batch"].get<double>(), 0.02);
    EXPECT_EQ(ins["passes"].get<int>(), 4);
    EXPECT_EQ(ins["reject_worse"].get<bool>(), true);
    EXPECT_LE(j["insertion_log"]["passes"].size(), 4u);
    // The optimised tree is cheaper than the median tree it started from.
    const auto r2 = run_accelscope(
        args("build", kScene, "--builder median-spatial --json", quoted(dir / "m.json")));
    ASSERT_EQ(r2.exit_code, 0) << r2.output;
    EXPECT_LT(j["sah_cost"].get<double>(), read_json(dir / "m.json")["sah_cost"].get<double>());
}

TEST(CliBuild, IncrementalReportsPassesAndEchoesParameters) {
    TempDir dir;
    for (const char* extra : {"", " --parallel --parallel-batch 64", " --plain-bhh13"}) {
        SCOPED_TRACE(extra);
        const auto r = run_accelscope(args("build", kScene,
                                           std::string("--builder incremental --order morton "
                                                       "--update-growth 3 --json ") +
                                               quoted(dir / "i.json") + extra));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find("insertions"), std::string::npos) << r.output;
        const auto j = read_json(dir / "i.json");
        expect_consistent(j);
        expect_pass_log(j);
        const auto& inc = j["params"]["incremental"];
        EXPECT_EQ(inc["order"], "morton");
        EXPECT_DOUBLE_EQ(inc["update_growth"].get<double>(), 3.0);
        const std::string e = extra;
        EXPECT_EQ(inc["parallel"].get<bool>(), e.find("--parallel ") != std::string::npos);
        EXPECT_EQ(j["params"]["insertion"]["reject_worse"].get<bool>(),
                  e.find("plain") == std::string::npos);
        EXPECT_EQ(j["insertion_log"]["insertions"].get<uint64_t>(), j["triangles"].get<uint64_t>());
        EXPECT_GE(j["insertion_log"]["updates"].get<int>(), 2);
    }
}

TEST(CliBuild, InvalidInsertionOptionsNameOptionValueAndRange) {
    struct Case {
        const char* args;
        std::vector<const char*> words;  // all must appear in the message
    };
    const Case cases[] = {
        {"--builder insertion-opt --from fancy", {"from", "fancy", "binned-sah", "incremental"}},
        {"--builder insertion-opt --from insertion-opt", {"from", "insertion-opt", "valid"}},
        {"--builder insertion-opt --measure best", {"measure", "best", "comb", "random"}},
        {"--builder insertion-opt --batch 0", {"batch", "0", "range"}},
        {"--builder insertion-opt --batch 1.5", {"batch", "1.5", "range"}},
        {"--builder insertion-opt --min-improvement 2", {"min-improvement", "2", "range"}},
        {"--builder insertion-opt --window 0", {"window", "0", "range"}},
        {"--builder insertion-opt --time-budget -1", {"time-budget", "-1", "range"}},
        {"--builder incremental --order zigzag", {"order", "zigzag", "morton"}},
        {"--builder incremental --update-growth 0.5", {"update-growth", "0.5", "range", "0"}},
        {"--builder incremental --parallel-batch 0", {"parallel-batch", "0", "range"}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const auto r = run_accelscope(args("build", kScene, c.args));
        EXPECT_EQ(r.exit_code, 2) << r.output;
        for (const char* w : c.words)
            EXPECT_NE(r.output.find(w), std::string::npos) << w << "\n" << r.output;
    }
}
