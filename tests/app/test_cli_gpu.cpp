// `render --device gpu` and `bench --device gpu` (issue 16) on EGL surfaceless (llvmpipe here;
// skipped where no context can be made): the GPU render's PNG is byte for byte the CPU's in every
// mode, heatmaps included, for every GPU kernel (BVH stack, stackless, BVH4 and BVH8); bench
// reports the GPU's figures with full agreement with the CPU on hits and counts; structures and
// traversals without a kernel are usage errors naming the kernels there are. `--traversal dacrt`
// (issue 18): divide-and-conquer ray tracing through the task pool renders the CPU's picture
// modes byte for byte and benches against the structure's GPU kernel with full agreement.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "cli_runner.h"

using namespace accelscope::test;

namespace {

bool no_gpu(const RunResult& r) {
    return r.exit_code == 1 && r.output.find("no OpenGL context") != std::string::npos;
}

std::string bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(CliGpu, RenderOnTheGpuWritesTheCpusImage) {
    const TempDir dir;
    for (const char* traversal :
         {"stack", "stackless", "scalar --structure bvh4", "scalar --structure bvh8",
          "dda --structure grid", "ropes --structure kdtree", "short-stack --structure kdtree"})
        for (const char* mode :
             {"shaded", "depth", "normal", "prim-id", "box-tests", "prim-tests"}) {
            // The grid kernel's mailbox is smaller than the CPU's: its primitive tests differ.
            if (std::string(traversal).find("grid") != std::string::npos &&
                std::string(mode) == "prim-tests")
                continue;
            SCOPED_TRACE(std::string(traversal) + " " + mode);
            const std::string common = std::string("render --width 96 --height 64 --mode ") + mode +
                                       " --traversal " + traversal + " --out ";
            const RunResult g = run_accelscope(common + quoted(dir / "g.png") + " --device gpu");
            if (no_gpu(g)) GTEST_SKIP() << g.output;
            ASSERT_EQ(g.exit_code, 0) << g.output;
            EXPECT_NE(g.output.find("gpu"), std::string::npos);
            const RunResult c = run_accelscope(common + quoted(dir / "c.png"));
            ASSERT_EQ(c.exit_code, 0) << c.output;
            EXPECT_EQ(bytes(dir / "g.png"), bytes(dir / "c.png"));
        }
}

TEST(CliGpu, BenchReportsTheGpuAndItsAgreementWithTheCpu) {
    const TempDir dir;
    for (const char* rays : {"primary", "diffuse"}) {
        const auto out = dir / "b.json";
        const RunResult r =
            run_accelscope(std::string("bench --width 80 --height 50 --repeat 1 --rays ") + rays +
                           " --traversal stackless --device gpu --json " + quoted(out) +
                           (std::string(rays) == "diffuse" ? " --gpu-schedule persistent" : ""));
        if (no_gpu(r)) GTEST_SKIP() << r.output;
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const nlohmann::json j = read_json(out);
        EXPECT_EQ(j["device"], "gpu");
        EXPECT_EQ(j["agreement_cpu"].get<double>(), 1.0);
        EXPECT_EQ(j["counts_agreement_cpu"].get<double>(), 1.0);
        EXPECT_EQ(j["hits"], j["cpu"]["hits"]);
        EXPECT_EQ(j["checksum_t"].get<double>(), j["cpu"]["checksum_t"].get<double>());
        EXPECT_GT(j["mrays_per_s"].get<double>(), 0.0);
        EXPECT_FALSE(j["gpu_renderer"].get<std::string>().empty());
        if (std::string(rays) == "diffuse") {
            EXPECT_EQ(j["gpu_schedule"], "persistent");
            EXPECT_GE(j["gpu_persistent_rounds"].get<int>(), 1);
        }
    }
}

TEST(CliGpu, WithoutAKernelItIsAUsageError) {
    for (const char* args : {"--structure bvh8", "--traversal stack-axis"}) {
        const RunResult r = run_accelscope(std::string("bench --device gpu ") + args);
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find("no GPU kernel for"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("GPU kernels: bvh stack, bvh stackless, bvh4 scalar, bvh8 scalar"),
                  std::string::npos)
            << r.output;
    }
    const RunResult bad = run_accelscope("render --device tpu --out x.png");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

// The explorer's GPU tracers (headless): the view is traced by the kernel named, and the
// difference view counts no mismatch against the CPU (llvmpipe computes what the CPU does).
TEST(CliGpu, ViewTracesOnTheGpuWithADifferenceView) {
    const TempDir dir;
    for (const char* args :
         {"--tracer gpu-stack", "--tracer gpu-stackless", "--structure bvh8 --tracer gpu-scalar",
          "--structure kdtree --tracer gpu-short-stack"}) {
        SCOPED_TRACE(args);
        const RunResult r = run_accelscope(
            std::string("view --headless --width 320 --height 200 --raytrace prim-id ") + args +
            " --difference --screenshot " + quoted(dir / "v.png"));
        if (r.exit_code == 1 && r.output.find("EGL") != std::string::npos) GTEST_SKIP() << r.output;
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find("kernel gpu "), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("pixels hit another primitive"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find(": 0 of "), std::string::npos) << r.output;
        EXPECT_NE(r.output.find(", 0 differ in t"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("gl errors  0"), std::string::npos) << r.output;
    }
    const RunResult bad = run_accelscope("view --headless --difference --tracer stack");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("--difference needs a GPU --tracer"), std::string::npos);
}

// "time every tracer": each tracer of the kind traces the view in turn (its CPU traversals, its
// GPU kernels, Embree's where built), each gets a row with its Mrays/s, and the view returns to
// the tracer chosen before.
TEST(CliGpu, TimeTracersTimesEveryTracerOfTheKindAndReturns) {
    const RunResult r = run_accelscope(
        "view --headless --width 160 --height 100 --structure bvh --raytrace depth --tracer "
        "stackless --time-tracers");
    if (r.exit_code == 1 && r.output.find("EGL") != std::string::npos) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* t : {"stack", "stack-axis", "stackless", "gpu-stack", "gpu-stackless"}) {
        const std::string row = "tracer     " + std::string(t) + " ";
        const size_t at = r.output.find(row);
        ASSERT_NE(at, std::string::npos) << t << "\n" << r.output;
        EXPECT_GT(std::stod(r.output.substr(at + 27, 9)), 0.0) << r.output.substr(at, 60);
    }
    // Back on the CPU's stackless (a GPU kernel names its renderer).
    EXPECT_NE(r.output.find("image shown, kernel scalar"), std::string::npos) << r.output;
    const RunResult bad = run_accelscope("view --headless --time-tracers");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("--time-tracers needs --raytrace"), std::string::npos);
}

// `build --builder gpu-lbvh` (issue 18): the GPU's passes timed, and the tree the CPU's lbvh
// builds (on llvmpipe the codes are bit for bit the CPU's, so the trees are equal).
TEST(CliGpu, GpuLbvhBuildsTheLbvhTree) {
    const TempDir dir;
    const auto gpu = dir / "g.json", cpu = dir / "c.json";
    const RunResult g =
        run_accelscope("build procedural:sphere:40000 --builder gpu-lbvh --json " + quoted(gpu));
    if (g.exit_code != 0 && g.output.find("no OpenGL context") != std::string::npos)
        GTEST_SKIP() << g.output;
    ASSERT_EQ(g.exit_code, 0) << g.output;
    EXPECT_NE(g.output.find("gpu passes "), std::string::npos) << g.output;
    ASSERT_EQ(run_accelscope("build procedural:sphere:40000 --builder lbvh --json " + quoted(cpu))
                  .exit_code,
              0);
    const nlohmann::json a = read_json(gpu), b = read_json(cpu);
    EXPECT_EQ(a["builder"], "gpu-lbvh");
    EXPECT_GT(a["gpu"]["seconds"].get<double>(), 0.0);
    EXPECT_GT(a["gpu"]["dispatches"].get<int>(), 30);
    EXPECT_EQ(a["nodes"], b["nodes"]);
    EXPECT_EQ(a["leaves"], b["leaves"]);
    EXPECT_EQ(a["depth_max"], b["depth_max"]);
    EXPECT_NEAR(a["sah_cost"].get<double>(), b["sah_cost"].get<double>(),
                1e-3 * b["sah_cost"].get<double>());
}

// `build --builder gpu-sah` (issue 18, VBHH13's task pool): a tree within 5% of the CPU binned
// SAH's cost, the task records and worker dispatches reported; --bins past the shared memory's
// 32 is a usage error naming the range.
TEST(CliGpu, GpuSahBuildsThroughTheTaskPool) {
    const TempDir dir;
    const auto gpu = dir / "g.json", cpu = dir / "c.json";
    const RunResult g =
        run_accelscope("build procedural:sphere:20000 --builder gpu-sah --json " + quoted(gpu));
    if (g.exit_code != 0 && g.output.find("no OpenGL context") != std::string::npos)
        GTEST_SKIP() << g.output;
    ASSERT_EQ(g.exit_code, 0) << g.output;
    EXPECT_NE(g.output.find("task pool          "), std::string::npos) << g.output;
    ASSERT_EQ(
        run_accelscope("build procedural:sphere:20000 --builder binned-sah --json " + quoted(cpu))
            .exit_code,
        0);
    const nlohmann::json a = read_json(gpu), b = read_json(cpu);
    EXPECT_LE(a["sah_cost"].get<double>(), 1.05 * b["sah_cost"].get<double>());
    EXPECT_GT(a["gpu"]["pool_tasks"].get<int>(), 1000);
    EXPECT_GT(a["gpu"]["pool_rounds"].get<int>(), 0);
    const RunResult bins = run_accelscope("build --builder gpu-sah --bins 64");
    EXPECT_EQ(bins.exit_code, 2) << bins.output;
    EXPECT_NE(bins.output.find("outside gpu-sah's range [2, 32]"), std::string::npos)
        << bins.output;
}

// The explorer on a gpu-sah tree: its task pool in the Statistics panel and the boxes coloured
// by the phase that built each node (view --color-by phase), drawn without GL errors.
TEST(CliGpu, TheExplorerShowsAGpuSahTreesTaskPool) {
    const RunResult r = run_accelscope(
        "view procedural:sphere:8000 --build gpu-sah --color-by phase --depth-max 8 --headless "
        "--width 640 --height 400");
    if (r.exit_code != 0 && r.output.find("EGL") != std::string::npos) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("gpu-sah BVH of "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("gl errors  0"), std::string::npos) << r.output;
}

// DACRT traverses no structure: whatever kind is built, its hits are the CPU's, so the picture
// modes are the CPU's images byte for byte (its heatmaps count cells and pairs instead).
TEST(CliGpu, DacrtRendersTheCpusImageAndBenchesAgainstTheKernel) {
    const TempDir dir;
    for (const char* structure : {"bvh", "kdtree"})
        for (const char* mode : {"shaded", "depth", "prim-id"}) {
            SCOPED_TRACE(std::string(structure) + " " + mode);
            const std::string common = std::string("render --width 96 --height 64 --mode ") + mode +
                                       " --structure " + structure + " --out ";
            const RunResult g =
                run_accelscope(common + quoted(dir / "g.png") + " --device gpu --traversal dacrt");
            if (no_gpu(g)) GTEST_SKIP() << g.output;
            ASSERT_EQ(g.exit_code, 0) << g.output;
            EXPECT_NE(g.output.find("dacrt (no structure traversed), gpu"), std::string::npos)
                << g.output;
            const RunResult c = run_accelscope(common + quoted(dir / "c.png"));
            ASSERT_EQ(c.exit_code, 0) << c.output;
            EXPECT_EQ(bytes(dir / "g.png"), bytes(dir / "c.png"));
        }
    const auto out = dir / "b.json";
    const RunResult b = run_accelscope(
        "bench --width 80 --height 50 --repeat 1 --rays diffuse --traversal dacrt --device gpu "
        "--json " +
        quoted(out));
    ASSERT_EQ(b.exit_code, 0) << b.output;
    EXPECT_NE(b.output.find("dacrt / kernel"), std::string::npos) << b.output;
    const nlohmann::json j = read_json(out);
    EXPECT_EQ(j["gpu_method"], "dacrt");
    EXPECT_EQ(j["agreement_cpu"].get<double>(), 1.0);
    EXPECT_EQ(j["hits"], j["cpu"]["hits"]);
    EXPECT_EQ(j["checksum_t"].get<double>(), j["cpu"]["checksum_t"].get<double>());
    EXPECT_EQ(j["gpu_kernel"]["traversal"], "stack");
    EXPECT_EQ(j["gpu_kernel"]["hits"], j["hits"]);
    EXPECT_GT(j["dacrt"]["tasks"].get<int>(), 10);
    EXPECT_GT(j["dacrt"]["prim_tests"].get<double>(), 0.0);
    EXPECT_GT(j["dacrt_over_kernel"].get<double>(), 0.0);
    // It needs the GPU and hands out no rays; other commands refuse it.
    for (const auto& [args, says] :
         {std::pair{"bench --traversal dacrt", "add --device gpu"},
          std::pair{"bench --traversal dacrt --device gpu --gpu-schedule tiles", "no schedule"},
          std::pair{"trace --traversal dacrt", "bench and render take it"}}) {
        const RunResult r = run_accelscope(args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(says), std::string::npos) << args << "\n" << r.output;
    }
    const RunResult v = run_accelscope(
        "view --headless --width 240 --height 150 --raytrace prim-id --structure grid --tracer "
        "gpu-dacrt --difference --screenshot " +
        quoted(dir / "v.png"));
    ASSERT_EQ(v.exit_code, 0) << v.output;
    EXPECT_NE(v.output.find("kernel gpu dacrt"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find(": 0 of "), std::string::npos) << v.output;
    EXPECT_NE(v.output.find(", 0 differ in t"), std::string::npos) << v.output;
}
