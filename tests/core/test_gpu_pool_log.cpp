// The task pool's timeline (core/bvh/build/gpu_pool_log.h): every record lands in one slice of
// the pool's clock under its phase, and a slice's busy workers are its distinct workgroups.
#include <gtest/gtest.h>

#include "core/bvh/build/gpu_pool_log.h"

using namespace accelscope;

TEST(GpuPoolLog, TimelineCountsEveryRecordOnceAndDistinctWorkers) {
    GpuPoolLog log;
    // 100 pops: phase by index, workgroup i % 4 in the first half, 7 in the second.
    for (uint32_t i = 0; i < 100; ++i) {
        log.sequence.push_back(i);
        log.workgroup.push_back(i < 50 ? i % 4 : 7);
        log.phase.push_back(uint8_t(i % 3));
    }
    const GpuPoolTimeline t = pool_timeline(log, 2);
    ASSERT_EQ(t.clock.size(), 2u);
    EXPECT_DOUBLE_EQ(t.clock[0], 25.0);
    EXPECT_DOUBLE_EQ(t.small[0] + t.bin[0] + t.partition[0], 50.0);
    EXPECT_DOUBLE_EQ(t.small[1] + t.bin[1] + t.partition[1], 50.0);
    EXPECT_DOUBLE_EQ(t.small[0], 17.0);  // i = 0, 3, ..., 48
    EXPECT_DOUBLE_EQ(t.workers[0], 4.0);
    EXPECT_DOUBLE_EQ(t.workers[1], 1.0);
    EXPECT_TRUE(pool_timeline(GpuPoolLog{}, 10).clock.empty());
}
