// The wide BVHs in the traversal stepper (docs/algorithms.md sections 7.1 and 9): each wide node
// step reports one wide_lanes event after its box tests, and the event says what the traversal
// then did:
//  - the lanes used are the node's children, the lanes hit are its box tests that hit, in lane
//    order;
//  - closest hit: the order is by entry distance, nearest first (ties by lane); any hit: lane
//    order;
//  - the next node entered is the first lane's child, and the pushes that follow are the other
//    lanes last-visited first;
//  - the replayed state shows those lanes (children, entry distances) until the next node is
//    entered, and the event round-trips through its 16 bytes and is explained.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <vector>

#include "assets/procedural.h"
#include "core/accel/traversals.h"
#include "core/bvh/build/build.h"
#include "core/observer/event_recorder.h"
#include "core/stepper/step_explanation.h"
#include "core/stepper/trace_replay.h"
#include "core/wide/collapse.h"
#include "core/wide/wide_traverse.h"
#include "ray_sampling.h"

using namespace accelscope;

namespace {

template <int W>
struct WideFixture {
    Scene scene = make_default_scene();
    WideBvh<W> wide;
    std::vector<Ray> rays;
    WideFixture() {
        const Bvh bin = build_bvh(scene, BvhBuildParams{});
        wide = collapse_bvh<W>(bin, scene.triangles.data());
        rays = test::random_rays(scene.bounds, 400, 11);
        const std::vector<Ray> cam = test::camera_rays(scene.bounds, 20, 20);
        rays.insert(rays.end(), cam.begin(), cam.end());
    }
};

// Checks every wide_lanes event of one recording against the events around it; returns how many
// it checked.
template <int W>
size_t check_recording(const WideBvh<W>& b, const std::vector<Event>& ev, bool closest) {
    size_t checked = 0;
    size_t entered = 0;  // index of the last NodeEnter
    for (size_t i = 0; i < ev.size(); ++i) {
        if (ev[i].type == EventType::NodeEnter) entered = i;
        if (ev[i].type != EventType::WideLanes) continue;
        ++checked;
        const WideLanes w = wide_lanes_of(ev[i]);
        EXPECT_EQ(w.width, W);
        EXPECT_EQ(w.by_distance, closest);
        EXPECT_EQ(ev[i].node, ev[entered].node) << "the event names the node entered";
        // The node's children: which lanes hold one.
        const WideNode<W>* node = nullptr;
        for (const WideNode<W>& n : b.nodes)
            if (wide_node_id(b, uint32_t(&n - b.nodes.data())) == ev[i].node) node = &n;
        if (node == nullptr) {
            ADD_FAILURE() << "no wide node " << ev[i].node;
            return checked;
        }
        std::vector<int> lanes;
        for (int l = 0; l < W; ++l)
            if (node->child[l] != kWideEmpty) lanes.push_back(l);
        EXPECT_EQ(std::popcount(unsigned(w.used)), int(lanes.size()));
        // The box tests since the node was entered, one per used lane in lane order.
        std::vector<Event> boxes;
        for (size_t k = entered + 1; k < i; ++k)
            if (ev[k].type == EventType::BoxTest) boxes.push_back(ev[k]);
        EXPECT_EQ(boxes.size(), lanes.size());
        std::vector<int> hit_lanes;
        for (size_t k = 0; k < boxes.size() && k < lanes.size(); ++k) {
            EXPECT_TRUE((w.used >> lanes[k]) & 1u);
            EXPECT_EQ(boxes[k].node, wide_node_id(b, node->child[lanes[k]]));
            EXPECT_EQ(bool((w.hit >> lanes[k]) & 1u), boxes[k].flag != 0);
            if (boxes[k].flag) hit_lanes.push_back(lanes[k]);
        }
        // The order: nearest entry first for closest hit, by the keys of wide_order.h (the
        // entry distance's bits with the low lane bits cleared, then the lane), lane order for
        // any hit.
        std::vector<int> expect = hit_lanes;
        if (closest)
            std::sort(expect.begin(), expect.end(), [&](int x, int y) {
                const auto key_of = [&](int l) {
                    const size_t k =
                        size_t(std::find(lanes.begin(), lanes.end(), l) - lanes.begin());
                    return (std::bit_cast<uint32_t>(boxes[k].a) & ~uint32_t(W - 1)) | uint32_t(l);
                };
                return key_of(x) < key_of(y);
            });
        const std::vector<int> got(w.order, w.order + w.hit_count());
        EXPECT_EQ(got, expect);
        // What came next: the others pushed last-visited first, then the first one entered.
        if (expect.empty()) continue;
        size_t k = i + 1;
        for (size_t j = expect.size() - 1; j > 0; --j, ++k) {
            if (k >= ev.size()) break;
            EXPECT_EQ(ev[k].type, EventType::StackPush);
            EXPECT_EQ(ev[k].node, wide_node_id(b, node->child[expect[j]]));
        }
        EXPECT_LT(k, ev.size());
        if (k >= ev.size()) return checked;
        EXPECT_EQ(ev[k].type, EventType::NodeEnter);
        EXPECT_EQ(ev[k].node, wide_node_id(b, node->child[expect[0]]));
    }
    return checked;
}

template <int W>
void check_width() {
    const WideFixture<W> f;
    const Triangle* tris = f.scene.triangles.data();
    size_t checked = 0, hits = 0;
    for (const Ray& ray : f.rays) {
        EventRecorder closest, any;
        Hit hit;
        hits += intersect_closest_wide<W>(f.wide, tris, ray, hit, closest);
        intersect_any_wide<W>(f.wide, tris, ray, any);
        checked += check_recording(f.wide, closest.events, true);
        checked += check_recording(f.wide, any.events, false);
        if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(hits, f.rays.size() / 4);
    EXPECT_GT(checked, f.rays.size());  // the root is a wide node for every ray
}

}  // namespace

TEST(WideStepper, LanesEventsMatchTheBoxTestsAndTheVisitOrderBvh4) { check_width<4>(); }
TEST(WideStepper, LanesEventsMatchTheBoxTestsAndTheVisitOrderBvh8) { check_width<8>(); }

TEST(WideStepper, TheEventRoundTripsEveryMaskAndOrder) {
    for (unsigned used = 0; used < 256; used += 7) {
        WideLanes w;
        w.width = 8;
        w.used = uint8_t(used | 1u);
        w.hit = uint8_t(w.used & 0xA5u);
        w.by_distance = used % 2 == 0;
        int n = 0;
        for (int l = 7; l >= 0; --l)
            if ((w.hit >> l) & 1u) w.order[n++] = uint8_t(l);
        const Event e = wide_lanes_event(1234567u, w);
        EXPECT_EQ(e.node, 1234567u);
        EXPECT_EQ(wide_lanes_of(e), w);
        for (int l = 0; l < 8; ++l) EXPECT_EQ(w.rank_of(l) >= 0, bool((w.hit >> l) & 1u));
    }
}

TEST(WideStepper, TheReplayedStateShowsTheLanesUntilTheNextNode) {
    const WideFixture<8> f;
    size_t shown = 0;
    for (const Ray& ray : f.rays) {
        EventRecorder rec;
        Hit hit;
        intersect_closest_wide<8>(f.wide, f.scene.triangles.data(), ray, hit, rec);
        for (size_t i = 0; i < rec.events.size(); ++i) {
            const Event& e = rec.events[i];
            const TraceState s = replay_trace(rec.events, i + 1, ray);
            if (e.type == EventType::NodeEnter) {
                EXPECT_FALSE(s.wide);
            }
            if (e.type != EventType::WideLanes) continue;
            ++shown;
            ASSERT_TRUE(s.wide);
            EXPECT_EQ(s.wide_step.node, e.node);
            EXPECT_EQ(s.wide_step.lanes, wide_lanes_of(e));
            // Each hit lane shows its box test: a hit whose entry distance orders the lanes.
            float last_t = -1e30f;
            for (int r = 0; r < s.wide_step.lanes.hit_count(); ++r) {
                const BoxSeen& b = s.wide_step.lane[s.wide_step.lanes.order[r]];
                EXPECT_TRUE(b.hit);
                EXPECT_NE(b.node, kInvalidId);
                EXPECT_GE(b.t_enter, last_t);
                last_t = b.t_enter;
            }
            const std::string text = explain_event(Traversal::Bvh8Scalar, e);
            EXPECT_NE(text.find("at once"), std::string::npos) << text;
            if (s.wide_step.lanes.hit_count() > 0) {
                EXPECT_NE(text.find("lane " + std::to_string(s.wide_step.lanes.order[0])),
                          std::string::npos)
                    << text;
            }
        }
    }
    EXPECT_GT(shown, f.rays.size());
}
