// Ctrl-C (SIGINT) in long CLI jobs and the memory estimates checked before large allocations,
// end to end: the real executable, a real signal, the files it leaves behind.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.h"

extern char** environ;

namespace accelscope::test {
namespace {

// ThreadSanitizer runs the child 5-15x slower (the 1.2 GiB image alone takes seconds to fill).
#ifdef __SANITIZE_THREAD__
constexpr double kSlowdown = 6.0;
#else
constexpr double kSlowdown = 1.0;
#endif

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The accelscope child: stdout and stderr in files of `dir`, SIGINT at its default disposition
// (a shell may have started the test runner with SIGINT ignored; the child must see the signal).
struct Child {
    pid_t pid = -1;
    fs::path out, err;

    Child(const TempDir& dir, const std::vector<std::string>& args) {
        out = dir / "stdout.txt";
        err = dir / "stderr.txt";
        std::vector<std::string> all = {accelscope_exe().string()};
        all.insert(all.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawnattr_t attr;
        posix_spawnattr_init(&attr);
        sigset_t def, none;
        sigemptyset(&def);
        sigaddset(&def, SIGINT);
        sigemptyset(&none);
        posix_spawnattr_setsigdefault(&attr, &def);
        posix_spawnattr_setsigmask(&attr, &none);
        posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
        if (posix_spawn(&pid, argv[0], &fa, &attr, argv.data(), environ) != 0) pid = -1;
        posix_spawn_file_actions_destroy(&fa);
        posix_spawnattr_destroy(&attr);
    }
    ~Child() {
        if (pid > 0 && !reaped) {
            kill(pid, SIGKILL);
            waitpid(pid, nullptr, 0);
        }
    }

    // Waits until stderr (or stdout) contains `text`; false after `seconds` or if the child ended.
    bool wait_for(const std::string& text, double seconds) {
        seconds *= kSlowdown;
        const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (std::chrono::steady_clock::now() < end) {
            if (read_file(err).find(text) != std::string::npos ||
                read_file(out).find(text) != std::string::npos)
                return true;
            int status = 0;
            if (waitpid(pid, &status, WNOHANG) == pid) {
                reaped = true;
                exit_status = status;
                return false;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return false;
    }

    // The exit code, or -1 when it had not ended within `seconds` (or ended by a signal).
    int wait_exit(double seconds) {
        seconds *= kSlowdown;
        const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (!reaped && std::chrono::steady_clock::now() < end) {
            int status = 0;
            if (waitpid(pid, &status, WNOHANG) == pid) {
                reaped = true;
                exit_status = status;
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        if (!reaped || !WIFEXITED(exit_status)) return -1;
        return WEXITSTATUS(exit_status);
    }

    bool reaped = false;
    int exit_status = 0;
};

// Nothing named like `name` (the output or its part file) is left in `dir`.
void expect_no_output(const TempDir& dir, const std::string& name) {
    for (const auto& e : fs::directory_iterator(dir.path()))
        EXPECT_EQ(e.path().filename().string().rfind(name, 0), std::string::npos)
            << "left behind: " << e.path();
}

TEST(CliInterrupt, RenderOfABigImageSaysItsCostAndStopsOnSigint) {
    const TempDir dir;
    Child c(dir, {"render", "procedural:sphere:20000", "--width", "8192", "--height", "8192",
                  "--out", (dir / "big.png").string()});
    ASSERT_GT(c.pid, 0);
    // The cost, said before the work starts.
    ASSERT_TRUE(c.wait_for("primary rays", 30.0)) << read_file(c.err);
    const std::string cost = read_file(c.err);
    EXPECT_NE(cost.find("render: 8192 x 8192 = 67108864 pixels, 67108864 primary rays, about "
                        "1.2 GiB"),
              std::string::npos)
        << cost;
    // Into the render itself (the scene and its BVH take well under a second), then Ctrl-C.
    std::this_thread::sleep_for(std::chrono::milliseconds(int(1500 * kSlowdown)));
    ASSERT_EQ(kill(c.pid, SIGINT), 0);
    const int rc = c.wait_exit(30.0);
    const std::string err = read_file(c.err);
    EXPECT_EQ(rc, 130) << err;
    EXPECT_NE(err.find("render: interrupted (SIGINT) during render, no output written"),
              std::string::npos)
        << err;
    EXPECT_EQ(read_file(c.out).find("wrote"), std::string::npos) << read_file(c.out);
    expect_no_output(dir, "big.png");
}

TEST(CliInterrupt, BuildStopsOnSigintAndWritesNoJson) {
    const TempDir dir;
    // sweep-sah over 2M triangles: several seconds on these machines.
    Child c(dir, {"build", "procedural:soup:2000000", "--builder", "sweep-sah", "--json",
                  (dir / "stats.json").string()});
    ASSERT_GT(c.pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    ASSERT_EQ(kill(c.pid, SIGINT), 0);
    const int rc = c.wait_exit(30.0);
    const std::string err = read_file(c.err);
    EXPECT_EQ(rc, 130) << err;
    EXPECT_NE(err.find("build: interrupted (SIGINT) during "), std::string::npos) << err;
    EXPECT_NE(err.find(", no output written"), std::string::npos) << err;
    EXPECT_EQ(read_file(c.out).find("build time"), std::string::npos) << read_file(c.out);
    expect_no_output(dir, "stats.json");
}

TEST(CliInterrupt, BenchStopsOnSigintAndWritesNoJson) {
    const TempDir dir;
    Child c(dir, {"bench", "procedural:sphere:20000", "--width", "2048", "--height", "2048",
                  "--repeat", "100", "--json", (dir / "bench.json").string()});
    ASSERT_GT(c.pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    ASSERT_EQ(kill(c.pid, SIGINT), 0);
    const int rc = c.wait_exit(30.0);
    const std::string err = read_file(c.err);
    EXPECT_EQ(rc, 130) << err;
    EXPECT_NE(err.find("bench: interrupted (SIGINT) during tracing, no output written"),
              std::string::npos)
        << err;
    expect_no_output(dir, "bench.json");
}

TEST(CliInterrupt, ASecondSigintEndsAtOnce) {
    const TempDir dir;
    Child c(dir, {"render", "procedural:sphere:20000", "--width", "8192", "--height", "8192",
                  "--out", (dir / "big.png").string()});
    ASSERT_GT(c.pid, 0);
    ASSERT_TRUE(c.wait_for("primary rays", 30.0)) << read_file(c.err);
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    ASSERT_EQ(kill(c.pid, SIGINT), 0);
    ASSERT_TRUE(c.wait_for("stopping", 10.0)) << read_file(c.err);
    ASSERT_EQ(kill(c.pid, SIGINT), 0);
    const int rc = c.wait_exit(30.0);
    EXPECT_EQ(rc, 130) << read_file(c.err);
    expect_no_output(dir, "big.png");
}

// --- memory estimates (ACCELSCOPE_MEMORY_LIMIT stands in for a small machine) -----------------

TEST(CliMemoryLimit, RenderRefusesAnImageLargerThanTheMemoryBeforeLoading) {
    const TempDir dir;
    const RunResult r =
        run_accelscope(args("render", "--width 16384 --height 16384 --out", quoted(dir / "x.png")),
                       {}, {}, "ACCELSCOPE_MEMORY_LIMIT=1G");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("render --width 16384 --height 16384 (268435456 pixels: samples, "
                            "image, PNG encoding) needs about 5.0 GiB (estimate), more than "
                            "this machine has available: 1.0 GiB (ACCELSCOPE_MEMORY_LIMIT=1G)"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("scene "), std::string::npos) << "nothing loaded: " << r.output;
    expect_no_output(dir, "x.png");
}

TEST(CliMemoryLimit, BuildRefusesAStructureLargerThanTheMemory) {
    // The scene (20000 triangles, ~1 MiB) fits; its binned-SAH BVH (~2.4 MiB estimated) does not.
    const RunResult r =
        run_accelscope(args("build procedural:sphere:20000"), {}, {}, "ACCELSCOPE_MEMORY_LIMIT=2M");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("procedural:sphere:20000: building the BVH binned-sah over "),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("(ACCELSCOPE_MEMORY_LIMIT=2M)"), std::string::npos) << r.output;
    const RunResult kd = run_accelscope(args("build procedural:sphere:20000 --structure kdtree"),
                                        {}, {}, "ACCELSCOPE_MEMORY_LIMIT=4M");
    EXPECT_EQ(kd.exit_code, 1) << kd.output;
    EXPECT_NE(kd.output.find("building the kd-tree SAH over "), std::string::npos) << kd.output;
}

TEST(CliMemoryLimit, ScenesLargerThanTheMemoryAreRefusedBeforeTheyAreMade) {
    const RunResult r = run_accelscope(args("info procedural:soup:20000000"), {}, {},
                                       "ACCELSCOPE_MEMORY_LIMIT=100M");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("procedural:soup:20000000: procedural scene 'soup' makes about "
                            "20000000 triangles, which needs about 915.5 MiB (estimate), more "
                            "than this machine has available: 100.0 MiB"),
              std::string::npos)
        << r.output;
    const TempDir dir;
    {
        std::ofstream obj(dir / "tri.obj");
        obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    }
    const RunResult f =
        run_accelscope(args("info", quoted(dir / "tri.obj")), {}, {}, "ACCELSCOPE_MEMORY_LIMIT=10");
    EXPECT_EQ(f.exit_code, 1) << f.output;
    EXPECT_NE(f.output.find("tri.obj: reading it whole (32 bytes) needs about 32 bytes "
                            "(estimate), more than this machine has available: 10 bytes"),
              std::string::npos)
        << f.output;
}

}  // namespace
}  // namespace accelscope::test
