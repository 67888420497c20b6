// The background build: a build completes into a new structure while the caller keeps polling, a
// cancelled build of a slow scene stops and leaves the list as it was, and auto-rebuild waits for
// the parameters to settle and replaces the active structure.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "assets/procedural.h"
#include "ui/build_controller.h"

using namespace accelscope;
using namespace std::chrono_literals;
using Clock = BuildController::Clock;

namespace {

// Polls like the frame loop does until no build runs; returns the number of polls.
int poll_until_idle(BuildController& c, ExplorerState& state, std::chrono::seconds limit = 120s) {
    const auto end = Clock::now() + limit;
    int polls = 0;
    do {
        c.update(state);
        ++polls;
        std::this_thread::sleep_for(2ms);
    } while (state.build_running && Clock::now() < end);
    return polls;
}

TEST(BuildController, BuildCompletesIntoNewActiveStructure) {
    const Scene scene = make_sphere(20000);
    ExplorerState state;
    BuildController c(scene);
    c.build_now(state, BvhBuildParams{});
    ASSERT_EQ(state.structures.size(), 1u);

    state.params.builder = BvhBuilder::MedianObject;
    state.params.max_leaf = 2;
    state.build_requested = true;
    EXPECT_TRUE(c.update(state) || state.build_running);  // started, not finished inside update
    EXPECT_FALSE(state.build_requested);
    poll_until_idle(c, state);

    ASSERT_EQ(state.structures.size(), 2u);
    const BuiltStructure* a = state.structures.active();
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->name, "BVH median-object #2");
    EXPECT_EQ(a->params.max_leaf, 2u);
    EXPECT_GT(a->stats.nodes, 0u);
    EXPECT_EQ(a->stats.primitives, scene.size());
    // The state mirrors the active structure.
    EXPECT_TRUE(state.has_bvh);
    EXPECT_EQ(state.stats.nodes, a->stats.nodes);
    EXPECT_EQ(state.built_params.builder, BvhBuilder::MedianObject);
    EXPECT_FLOAT_EQ(state.build_progress, 1.0f);
    EXPECT_TRUE(state.log.contains("built BVH median-object #2 in "));
}

TEST(BuildController, CancelStopsRunningBuildAndKeepsList) {
    const Scene scene = make_random_soup(1000000);
    ExplorerState state;
    BuildController c(scene);
    BvhBuildParams quick;
    quick.builder = BvhBuilder::MedianSpatial;
    c.build_now(state, quick);
    ASSERT_EQ(state.structures.size(), 1u);
    const uint32_t before = state.structures.active_serial();
    const uint64_t nodes_before = state.stats.nodes;

    // A serial sweep-SAH build of a million triangles takes seconds.
    state.params.builder = BvhBuilder::SweepSah;
    state.params.parallel = false;
    state.build_requested = true;
    c.update(state);
    ASSERT_TRUE(state.build_running);
    // The UI keeps polling (drawing) while it runs.
    for (int i = 0; i < 50; ++i) {
        std::this_thread::sleep_for(4ms);
        EXPECT_FALSE(c.update(state));
    }
    ASSERT_TRUE(state.build_running) << "the build finished before it could be cancelled";

    const auto t0 = Clock::now();
    state.cancel_requested = true;
    poll_until_idle(c, state);
    const double stop_s = std::chrono::duration<double>(Clock::now() - t0).count();
    EXPECT_FALSE(state.build_running);
    EXPECT_FALSE(state.cancel_requested);
    EXPECT_LT(stop_s, 5.0);
    RecordProperty("stop_ms", int(stop_s * 1000.0));

    ASSERT_EQ(state.structures.size(), 1u);
    EXPECT_EQ(state.structures.active_serial(), before);
    EXPECT_EQ(state.stats.nodes, nodes_before);
    EXPECT_EQ(state.built_params.builder, BvhBuilder::MedianSpatial);
    EXPECT_TRUE(state.log.contains("BVH sweep-sah build cancelled after "));
}

TEST(BuildController, AutoRebuildDebouncesAndReplacesActive) {
    const Scene scene = make_sphere(5000);
    ExplorerState state;
    BuildController c(scene);
    c.build_now(state, state.params);
    state.auto_rebuild = true;
    const auto t0 = Clock::now();
    c.update(state, t0);
    EXPECT_FALSE(state.build_running);  // turning the option on builds nothing

    // Dragging a value: a change every frame, no build until it settles.
    for (uint32_t i = 0; i < 5; ++i) {
        state.params.max_leaf = 5 + i;
        c.update(state, t0 + i * 20ms);
        EXPECT_FALSE(state.build_running);
        EXPECT_TRUE(state.rebuild_pending);
    }
    const auto settled = t0 + 80ms + BuildController::kAutoRebuildDelay;
    c.update(state, settled);
    EXPECT_FALSE(state.rebuild_pending);
    poll_until_idle(c, state);

    ASSERT_EQ(state.structures.size(), 1u);  // replaced, not added
    EXPECT_EQ(state.structures.active()->name, "BVH binned-sah #2");
    EXPECT_EQ(state.structures.active()->params.max_leaf, 9u);
    EXPECT_EQ(state.built_params.max_leaf, 9u);
    EXPECT_TRUE(state.log.contains("(auto-rebuild)"));

    // Off: a change builds nothing.
    state.auto_rebuild = false;
    state.params.max_leaf = 3;
    c.update(state, settled + 1s);
    c.update(state, settled + 2s);
    EXPECT_FALSE(state.build_running);
    EXPECT_EQ(state.structures.active()->params.max_leaf, 9u);
}

TEST(BuildController, AutoRebuildReplacesTheStructureActiveAtItsStart) {
    // The rebuild must still be running when the user switches: a one-thread sweep-SAH build of
    // 200k triangles takes far longer than the few statements between start and switch (a fast
    // build could finish inside the update() that starts it, and the switch would come after).
    const Scene scene = make_random_soup(200000);
    ExplorerState state;
    state.params.builder = BvhBuilder::SweepSah;
    state.params.parallel = false;
    BuildController c(scene);
    c.build_now(state, state.params);
    c.build_now(state, state.params);
    state.structures.set_active(0);
    state.auto_rebuild = true;
    const auto t0 = Clock::now();
    c.update(state, t0);
    state.params.max_leaf = 8;
    c.update(state, t0);
    c.update(state, t0 + BuildController::kAutoRebuildDelay);  // starts the rebuild of #1
    ASSERT_TRUE(state.build_running);
    state.structures.set_active(1);  // the user switches meanwhile
    poll_until_idle(c, state);
    ASSERT_EQ(state.structures.size(), 2u);
    EXPECT_EQ(state.structures.items()[0].name, "BVH sweep-sah #3");
    EXPECT_EQ(state.structures.items()[0].params.max_leaf, 8u);
    EXPECT_EQ(state.structures.items()[1].name, "BVH sweep-sah #2");
    EXPECT_EQ(state.structures.active_index(), 0u);  // the rebuilt one is shown
}

TEST(BuildController, NewBuildReplacesRunningOne) {
    const Scene scene = make_random_soup(1000000);
    ExplorerState state;
    BuildController c(scene);
    state.params.builder = BvhBuilder::SweepSah;
    state.params.parallel = false;
    state.build_requested = true;
    c.update(state);
    ASSERT_TRUE(state.build_running);
    state.params.builder = BvhBuilder::MedianSpatial;
    state.build_requested = true;
    const auto t0 = Clock::now();
    c.update(state);
    // The replaced build is asked to stop, not waited for.
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(),
              1.0);  // the old one alone takes ~10 s
    poll_until_idle(c, state);
    ASSERT_EQ(state.structures.size(), 1u);
    EXPECT_EQ(state.structures.active()->params.builder, BvhBuilder::MedianSpatial);
    EXPECT_TRUE(state.log.contains("cancelled: replaced by a new build"));
}

}  // namespace
