// The explorer's Cost lab (view --cost-lab, headless): it measures the active structure (SAH as
// `build` reports it with the same constants, EPO for a BVH and none for a kd-tree, counts and
// time per ray), runs a sweep and exports it (JSON with a setting per value, `best` the fastest,
// CSV a row each); bad sweep specs are usage errors.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "cli_runner.h"

using namespace accelscope::test;

TEST(CliCostLab, MeasuresTheActiveStructureAndExportsASweep) {
    const TempDir dir;
    const auto base = dir / "lab";
    const RunResult r = run_accelscope(
        "view --headless --width 640 --height 400 --cost-lab --cost-lab-rays diffuse "
        "--cost-lab-sweep max-leaf=2:8:3 --cost-lab-export " +
        quoted(base));
    if (r.exit_code == 1 && r.output.find("EGL") != std::string::npos) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("cost lab   BVH binned-sah #1 (stack): SAH "), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("diffuse rays"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("cost sweep 3 settings, best max-leaf = "), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("gl errors  0"), std::string::npos) << r.output;
    // The SAH the lab reports is the structure's (K_T = K_I = 1 both).
    const auto built = dir / "b.json";
    ASSERT_EQ(run_accelscope("build --json " + quoted(built)).exit_code, 0);
    const double sah = read_json(built)["sah_cost"].get<double>();
    const size_t at = r.output.find(": SAH ");
    EXPECT_NEAR(std::stod(r.output.substr(at + 6, 12)), sah, 1e-3 * sah);
    const nlohmann::json j = read_json(dir / "lab.json");
    ASSERT_EQ(j["settings"].size(), 3u);
    size_t fastest = 0;
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(j["settings"][i]["params"]["max-leaf"].get<double>(), 2.0 + 3.0 * double(i));
        EXPECT_GT(j["settings"][i]["epo"].get<double>(), 0.0);
        if (j["settings"][i]["ns_per_ray"] < j["settings"][fastest]["ns_per_ray"]) fastest = i;
    }
    EXPECT_EQ(j["best"]["index"], fastest);
    EXPECT_EQ(j["rays_kind"], "diffuse");
    std::ifstream csv(dir / "lab.csv");
    std::string line;
    size_t lines = 0;
    while (std::getline(csv, line)) ++lines;
    EXPECT_EQ(lines, 4u);
}

TEST(CliCostLab, AKdTreeHasNoEpoAndBadSpecsAreUsageErrors) {
    const RunResult r =
        run_accelscope("view --headless --width 320 --height 200 --structure kdtree --cost-lab");
    if (r.exit_code == 1 && r.output.find("EGL") != std::string::npos) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("(recursive): SAH "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("EPO -,"), std::string::npos) << r.output;
    for (const char* args : {"--cost-lab --cost-lab-sweep zz=1:2:2",
                             "--cost-lab --cost-lab-sweep kt=2:1:2", "--cost-lab-sweep kt=1:2:2"}) {
        const RunResult bad = run_accelscope(std::string("view --headless ") + args);
        EXPECT_EQ(bad.exit_code, 2) << args << "\n" << bad.output;
    }
}

TEST(CliCostLab, SweepsAcrossKindsOnTheGpuAndComparesNodeShares) {
    const TempDir dir;
    const auto base = dir / "lab";
    const RunResult r = run_accelscope(
        "view --headless --width 640 --height 400 --cost-lab --cost-lab-gpu --cost-lab-rank gpu "
        "--cost-lab-nodes --cost-lab-kinds bvh,grid --cost-lab-sweep max-leaf=2:8:2 "
        "--cost-lab-export " +
        quoted(base));
    if (r.exit_code == 1 && r.output.find("EGL") != std::string::npos) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // The active BVH timed on the GPU too, and compared node by node.
    EXPECT_NE(r.output.find(" primary rays; gpu "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("cost nodes "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("share correlation SAH pearson 0."), std::string::npos) << r.output;
    // The BVH's two settings and the grid's defaults (it has no max-leaf).
    EXPECT_NE(r.output.find("cost sweep 3 settings, best "), std::string::npos) << r.output;
    const nlohmann::json j = read_json(dir / "lab.json");
    ASSERT_EQ(j["kinds"].size(), 2u);
    EXPECT_EQ(j["kinds"][0]["settings"].size(), 2u);
    EXPECT_EQ(j["kinds"][1]["structure"], "grid");
    EXPECT_EQ(j["kinds"][1]["settings"].size(), 1u);
    double least = 1e300;
    for (const nlohmann::json& k : j["kinds"]) {
        EXPECT_EQ(k["ranked_by"], "gpu");
        for (const nlohmann::json& s : k["settings"]) {
            ASSERT_TRUE(s.contains("gpu_ns_per_ray")) << s;
            least = std::min(least, s["gpu_ns_per_ray"].get<double>());
        }
    }
    EXPECT_EQ(j["best"]["gpu_ns_per_ray"].get<double>(), least);
    const RunResult bad =
        run_accelscope("view --headless --cost-lab --cost-lab-rank gpu --cost-lab-sweep kt=1:2:2");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("--cost-lab-rank gpu needs --cost-lab-gpu"), std::string::npos);
}
