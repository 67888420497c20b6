// The optimisation replay panel's moves (ui/replay_state.h): start, step back and forward, to the
// end of the update, of the pass, and to the end; every move but a step forward stops auto-play.
#include <gtest/gtest.h>

#include "assets/procedural.h"
#include "core/bvh/build/build.h"
#include "core/bvh/replay/incremental_recording.h"
#include "ui/replay_state.h"

using namespace accelscope;

namespace {

std::shared_ptr<const InsertionRecording> small_recording() {
    const Scene scene = make_random_soup(600, 3);
    const BuildPrims prims = make_build_prims(scene);
    BvhBuildParams p;
    p.builder = BvhBuilder::MedianSpatial;
    InsertionOptParams ip;
    ip.batch_fraction = 0.05;
    ip.max_passes = 4;
    return std::make_shared<InsertionRecording>(
        record_insertion_optimisation(build_bvh(prims, p), prims, ip, SahCost{}));
}

}  // namespace

TEST(ReplayState, MovesFollowTheRecordedUpdatesAndPasses) {
    ReplayState s;
    replay_move(s, ReplayMove::End);  // no recording: nothing happens
    EXPECT_EQ(s.position, 0u);
    EXPECT_FALSE(s.has_recording());
    s.rec = small_recording();
    const InsertionRecording& r = *s.rec;
    ASSERT_GE(r.updates.size(), 3u);
    ASSERT_GE(r.tree_costs.size(), 3u);
    EXPECT_EQ(s.end_position(), r.events.size());

    replay_move(s, ReplayMove::Back);
    EXPECT_EQ(s.position, 0u) << "no step back before the start";
    s.playing = true;
    replay_move(s, ReplayMove::Forward);
    EXPECT_EQ(s.position, 1u);
    EXPECT_TRUE(s.playing) << "a step forward (auto-play's move) keeps playing";
    replay_move(s, ReplayMove::NextUpdate);
    EXPECT_EQ(s.position, r.updates[0].inserted[1] + 1);
    EXPECT_FALSE(s.playing);
    replay_move(s, ReplayMove::NextUpdate);
    EXPECT_EQ(s.position, r.updates[1].inserted[1] + 1);
    replay_move(s, ReplayMove::Back);
    EXPECT_EQ(s.position, r.updates[1].inserted[1]);
    replay_move(s, ReplayMove::NextPass);
    EXPECT_EQ(s.position, r.tree_costs[1] + 1);
    EXPECT_EQ(r.events[s.position - 1].type, EventType::TreeCost);
    replay_move(s, ReplayMove::End);
    EXPECT_EQ(s.position, r.events.size());
    replay_move(s, ReplayMove::Forward);
    EXPECT_EQ(s.position, r.events.size()) << "no step past the end";
    replay_move(s, ReplayMove::NextUpdate);
    EXPECT_EQ(s.position, r.events.size());
    replay_move(s, ReplayMove::Start);
    EXPECT_EQ(s.position, 0u);
}

TEST(ReplayState, IncrementalMovesFollowTheInsertionsAndGlobalUpdates) {
    const Scene scene = make_random_soup(700, 5);
    const BuildPrims prims = make_build_prims(scene);
    ReplayState s;
    s.rec = std::make_shared<InsertionRecording>(record_incremental_build(
        prims, IncrementalParams{}, InsertionOptParams{}, SahCost{}, true));
    const InsertionRecording& r = *s.rec;
    ASSERT_TRUE(s.incremental());
    ASSERT_EQ(r.insertions.size(), 700u);
    ASSERT_GE(r.global_updates.size(), 2u);
    replay_move(s, ReplayMove::NextInsertion);
    EXPECT_EQ(s.position, r.insertions[0].inserted + 1) << "the first triangle: the root";
    replay_move(s, ReplayMove::NextInsertion);
    EXPECT_EQ(s.position, r.insertions[1].inserted + 1);
    s.playing = true;
    replay_move(s, ReplayMove::NextGlobalUpdate);
    EXPECT_EQ(s.position, r.global_updates[0].end);
    EXPECT_FALSE(s.playing);
    EXPECT_EQ(r.events[s.position].type, EventType::LeafAdded)
        << "the next insertion follows the update";
    replay_move(s, ReplayMove::NextGlobalUpdate);
    EXPECT_EQ(s.position, r.global_updates[1].end);
    replay_move(s, ReplayMove::End);
    replay_move(s, ReplayMove::NextInsertion);
    EXPECT_EQ(s.position, r.events.size());
}
