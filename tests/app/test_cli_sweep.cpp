// accelscope sweep (app/cli/cmd_sweep.cpp, core/cost/sweep.h): every combination of the swept
// values is built and measured; `best` is the valid setting of least time per ray; the counts of
// the JSON are per ray and the CSV has a row per setting; EPO exists for BVHs and not for a
// kd-tree; bad --param specs, unknown or unused names and values out of range are usage errors
// naming the parameter.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "cli_runner.h"

using namespace accelscope::test;

namespace {

constexpr const char* kSmall = " --width 40 --height 25 --repeat 1";

}  // namespace

TEST(CliSweep, EverySettingIsMeasuredAndTheBestIsTheFastest) {
    const TempDir dir;
    const auto json = dir / "s.json", csv = dir / "s.csv";
    const RunResult r =
        run_accelscope(std::string("sweep --param max-leaf=1:7:3 --param kt=1:2:2 --rays diffuse") +
                       kSmall + " --json " + quoted(json) + " --csv " + quoted(csv));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("best       max-leaf = "), std::string::npos) << r.output;
    const nlohmann::json j = read_json(json);
    ASSERT_EQ(j["settings"].size(), 6u);
    EXPECT_EQ(j["axes"][0]["values"], nlohmann::json({1.0, 4.0, 7.0}));
    size_t fastest = 0;
    for (size_t i = 0; i < j["settings"].size(); ++i) {
        const nlohmann::json& s = j["settings"][i];
        EXPECT_EQ(s["params"]["max-leaf"], j["axes"][0]["values"][i / 2]);
        EXPECT_EQ(s["params"]["kt"], j["axes"][1]["values"][i % 2]);
        EXPECT_GT(s["sah_cost"].get<double>(), 0.0);
        EXPECT_GT(s["epo"].get<double>(), 0.0);
        EXPECT_GE(s["prim_tests_per_ray"].get<double>(), 0.0);
        EXPECT_GT(s["ns_per_ray"].get<double>(), 0.0);
        EXPECT_EQ(s["rays"], j["rays"]);
        if (s["ns_per_ray"] < j["settings"][fastest]["ns_per_ray"]) fastest = i;
    }
    EXPECT_EQ(j["best"]["index"], fastest);
    EXPECT_EQ(j["best"]["ns_per_ray"], j["settings"][fastest]["ns_per_ray"]);
    EXPECT_GT(j["best"]["speedup_over_defaults"].get<double>(), 0.0);
    EXPECT_TRUE(j["correlations"]["sah"].contains("pearson"));
    EXPECT_GE(j["correlations"]["combined"]["w"].get<double>(), 0.0);
    // Larger leaves: fewer steps, more triangle tests (the counts are the tree's, not noise).
    EXPECT_LT(j["settings"][4]["steps_per_ray"].get<double>(),
              j["settings"][0]["steps_per_ray"].get<double>());
    EXPECT_GT(j["settings"][4]["prim_tests_per_ray"].get<double>(),
              j["settings"][0]["prim_tests_per_ray"].get<double>());
    std::ifstream f(csv);
    std::string line;
    size_t lines = 0;
    while (std::getline(f, line)) ++lines;
    EXPECT_EQ(lines, 7u);
}

TEST(CliSweep, KdTreeAndGridSweepsHaveNoEpo) {
    const TempDir dir;
    for (const char* args : {"--structure kdtree --param empty-bonus=0:0.5:2 --rays shadow",
                             "--structure grid --param lambda=1:4:2 --rays random"}) {
        SCOPED_TRACE(args);
        const auto json = dir / "k.json";
        const RunResult r =
            run_accelscope(std::string("sweep ") + args + kSmall + " --json " + quoted(json));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const nlohmann::json j = read_json(json);
        ASSERT_EQ(j["settings"].size(), 2u);
        EXPECT_TRUE(j["settings"][0]["epo"].is_null());
        EXPECT_TRUE(j["correlations"]["epo"]["pearson"].is_null());
    }
}

TEST(CliSweep, BadParametersAreUsageErrors) {
    for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
             {"--param kt", "expected NAME=LO:HI:STEPS"},
             {"--param kt=1:2:0", "STEPS 1..64"},
             {"--param kt=2:1:3", "LO must not exceed HI"},
             {"--param zz=1:2:2", "bvh has no such parameter (kt, ki, max-leaf"},
             {"--param max-leaf=0:4:3", "max-leaf: 0 is outside the valid range [1, "},
             {"--param bins=4:32:3 --builder median-object", "bins: not used by these"},
             {"--param kt=1:2:2 --param ki=1:2:2 --param bins=2:4:2", "--param"},
             {"--param kt=1:2:2:log2", "expected NAME=LO:HI:STEPS"}}) {
        const RunResult r = run_accelscope("sweep " + args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    }
}

TEST(CliSweep, AcrossKindsEachKindTakesItsParametersAndTheBestIsTheFastestOfAll) {
    const TempDir dir;
    const auto json = dir / "k.json", csv = dir / "k.csv";
    const RunResult r = run_accelscope(
        std::string("sweep --kinds bvh,kdtree,grid --param kt=1:2:2 --param grid.lambda=1:4:2 "
                    "--rays random") +
        kSmall + " --json " + quoted(json) + " --csv " + quoted(csv));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("all kinds  SAH pearson"), std::string::npos) << r.output;
    const nlohmann::json j = read_json(json);
    ASSERT_EQ(j["kinds"].size(), 3u);
    double least = 1e300;
    std::string fastest;
    for (const nlohmann::json& k : j["kinds"]) {
        ASSERT_EQ(k["settings"].size(), 2u) << k["structure"];
        const char* name = k["structure"] == "grid" ? "lambda" : "kt";
        EXPECT_EQ(k["axes"][0]["name"], name);
        for (const nlohmann::json& s : k["settings"]) {
            EXPECT_TRUE(s["params"].contains(name));
            if (s["ns_per_ray"].get<double>() < least) {
                least = s["ns_per_ray"].get<double>();
                fastest = k["structure"].get<std::string>();
            }
        }
    }
    EXPECT_EQ(j["best"]["ns_per_ray"].get<double>(), least);
    EXPECT_EQ(j["best"]["structure"], fastest);
    EXPECT_GT(j["best"]["speedup_over_fastest_defaults"].get<double>(), 0.0);
    EXPECT_TRUE(j["correlations"]["sah"]["pearson"].is_number());
    std::ifstream f(csv);
    std::string header, line;
    std::getline(f, header);
    EXPECT_EQ(header.rfind("structure,traversal,kt,lambda,sah_cost,", 0), 0u) << header;
    size_t rows = 0, grid_rows = 0;
    while (std::getline(f, line)) ++rows, grid_rows += line.rfind("grid,dda,,", 0) == 0;
    EXPECT_EQ(rows, 6u);
    EXPECT_EQ(grid_rows, 2u);  // the grid has no kt column value
}

TEST(CliSweep, OnTheGpuEverySettingIsTimedThereAndRankedByIt) {
    const TempDir dir;
    const auto json = dir / "g.json";
    const RunResult r =
        run_accelscope(std::string("sweep --device gpu --kinds bvh,bvh4 --param max-leaf=1:6:2") +
                       kSmall + " --json " + quoted(json));
    if (r.exit_code == 1 && r.output.find("no OpenGL context") != std::string::npos)
        GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("settings ranked by their gpu time"), std::string::npos) << r.output;
    const nlohmann::json j = read_json(json);
    double least = 1e300;
    for (const nlohmann::json& k : j["kinds"]) {
        EXPECT_EQ(k["ranked_by"], "gpu");
        EXPECT_TRUE(k["correlations_gpu"]["sah"].contains("pearson"));
        for (const nlohmann::json& s : k["settings"]) {
            ASSERT_TRUE(s.contains("gpu_ns_per_ray")) << s;
            EXPECT_GT(s["gpu_ns_per_ray"].get<double>(), 0.0);
            least = std::min(least, s["gpu_ns_per_ray"].get<double>());
        }
    }
    EXPECT_EQ(j["best"]["gpu_ns_per_ray"].get<double>(), least);
}

TEST(CliSweep, BadKindsAreUsageErrors) {
    for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
             {"--kinds bvh,bvh --param kt=1:2:2", "bvh is named twice"},
             {"--kinds bvh,grid --param grid.kt=1:2:2", "--param grid.kt: grid has no such"},
             {"--kinds bvh,kdtree --param lambda=1:2:2", "no kind of the sweep (bvh, kdtree)"},
             {"--kinds bvh,kdtree --param bvh4.kt=1:2:2", "bvh4 is not a kind of the sweep"},
             {"--kinds bvh,grid --traversal stack --param kt=1:2:2", "stack: grid has dda"},
             {"--kinds bvh,octree --param kt=1:2:2", "octree"}}) {
        const RunResult r = run_accelscope("sweep " + args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    }
}
