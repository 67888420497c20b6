// The memory estimates checked before large allocations (core/exec/memory_budget.h) and each
// structure kind's build estimate against what a build really takes.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdlib>
#include <string>

#include "assets/procedural.h"
#include "builder_lists.h"
#include "core/accel/accel_build.h"
#include "core/accel/structure_kinds.h"
#include "core/bvh/build/builders.h"
#include "core/exec/memory_budget.h"

namespace accelscope {
namespace {

// Sets ACCELSCOPE_MEMORY_LIMIT for the scope of one test.
class MemoryLimit {
  public:
    explicit MemoryLimit(const char* value) { setenv("ACCELSCOPE_MEMORY_LIMIT", value, 1); }
    ~MemoryLimit() { unsetenv("ACCELSCOPE_MEMORY_LIMIT"); }
};

TEST(MemoryBudget, ReadsWhatTheMachineHas) {
    unsetenv("ACCELSCOPE_MEMORY_LIMIT");
    const MemoryAvailable m = memory_available();
    // Every Linux since 3.14 has MemAvailable; a test machine has more than 64 MiB free.
    EXPECT_GT(m.bytes, uint64_t(64) << 20);
    EXPECT_NE(m.bytes, UINT64_MAX);
    EXPECT_FALSE(m.source.empty());
}

TEST(MemoryBudget, TheEnvironmentLimitReplacesItWithItsSuffixes) {
    {
        const MemoryLimit limit("123");
        EXPECT_EQ(memory_available().bytes, 123u);
        EXPECT_EQ(memory_available().source, "ACCELSCOPE_MEMORY_LIMIT=123");
    }
    {
        const MemoryLimit limit("64K");
        EXPECT_EQ(memory_available().bytes, 64u << 10);
    }
    {
        const MemoryLimit limit("3m");
        EXPECT_EQ(memory_available().bytes, 3u << 20);
    }
    {
        const MemoryLimit limit("2G");
        EXPECT_EQ(memory_available().bytes, uint64_t(2) << 30);
    }
    {
        // Malformed: ignored, the machine's figure applies.
        const MemoryLimit limit("lots");
        EXPECT_NE(memory_available().source.rfind("ACCELSCOPE_MEMORY_LIMIT", 0), 0u);
        EXPECT_GT(memory_available().bytes, 1000u);
    }
}

TEST(MemoryBudget, CheckNamesTheEstimateAndWhatIsAvailable) {
    const MemoryLimit limit("1M");
    EXPECT_EQ(check_memory("a small thing", 1000), "");
    EXPECT_EQ(check_memory("exactly the limit", 1u << 20), "");
    EXPECT_EQ(check_memory("a big thing", 3u << 20),
              "a big thing needs about 3.0 MiB (estimate), more than this machine has available: "
              "1.0 MiB (ACCELSCOPE_MEMORY_LIMIT=1M)");
}

TEST(MemoryBudget, FormatBytes) {
    EXPECT_EQ(format_bytes(512), "512 bytes");
    EXPECT_EQ(format_bytes(1536), "1.5 KiB");
    EXPECT_EQ(format_bytes(uint64_t(5) << 20), "5.0 MiB");
    EXPECT_EQ(format_bytes(uint64_t(5368709120)), "5.0 GiB");
}

TEST(MemoryBudget, BuildCheckNamesTheStructureAndTheTriangles) {
    const MemoryLimit limit("1M");
    AccelBuildParams p;
    p.kind = StructureKind::Bvh;
    p.bvh.builder = BvhBuilder::BinnedSah;
    EXPECT_EQ(check_build_memory(1000, p), "");
    const std::string err = check_build_memory(1'000'000, p);
    EXPECT_NE(err.find("building the BVH binned-sah over 1000000 triangles needs about"),
              std::string::npos)
        << err;
    EXPECT_NE(err.find("ACCELSCOPE_MEMORY_LIMIT=1M"), std::string::npos) << err;
    p.kind = StructureKind::Kdtree;
    EXPECT_NE(check_build_memory(1'000'000, p).find("kd-tree"), std::string::npos);
}

// Peak RSS growth of the process, in bytes (ru_maxrss only grows: a build that needs more than
// every earlier one raises it by what it took beyond the high-water mark).
uint64_t peak_rss() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return uint64_t(u.ru_maxrss) * 1024;
}

// Each kind's estimate is at least what its build takes beyond the scene, measured on a sphere
// (the same kind of scene the figures were measured on; a loose check that they do not
// underestimate, for the default parameters of each kind and every BVH builder).
TEST(MemoryBudget, EstimatesCoverWhatTheBuildsTake) {
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer's redzones and freed-memory quarantine raise the peak RSS by several times
    // (sweep-sah: 334 MB against 29 MB): the estimates are for the builds users run.
    GTEST_SKIP() << "peak RSS is not the build's under AddressSanitizer";
#endif
    const std::optional<Scene> scene = make_procedural("sphere", 200000);
    ASSERT_TRUE(scene);
    std::vector<AccelBuildParams> all;
    for (const BuilderRow& r : bvh_builders()) {
        if (!test::can_build_here(r)) continue;  // a GPU builder without its backend
        AccelBuildParams p;
        p.kind = StructureKind::Bvh;
        p.bvh.builder = r.id;
        all.push_back(p);
    }
    for (StructureKind k : {StructureKind::Kdtree, StructureKind::Grid}) {
        AccelBuildParams p;
        p.kind = k;
        all.push_back(p);
    }
    for (const AccelBuildParams& p : all) {
        const uint64_t estimate = adapter_of(p.kind).build_bytes(scene->size(), p);
        EXPECT_GT(estimate, 0u) << adapter_of(p.kind).title(p);
        const uint64_t before = peak_rss();
        {
            const Accel a = build_accel(*scene, p);
            ASSERT_FALSE(a.empty());
        }
        const uint64_t grew = peak_rss() - before;
        EXPECT_LE(grew, estimate) << adapter_of(p.kind).title(p) << ": the build raised the peak "
                                  << "RSS by " << grew << " bytes, more than its estimate";
    }
}

}  // namespace
}  // namespace accelscope
