// Predict mode (core/stepper/predict.h, issue 19): for every traversal of every kind on a set of
// rays, and for a BHH13 and a BHH15 recording, walking the stream decision by decision, each
// question's right answer is the next recorded deciding event (the node entered or pushed, the
// HDW11 state, the TA_B^rec case, the sibling an insertion chose), there are at least two choices
// and the right one is among them, and every stream has decisions.
#include <gtest/gtest.h>

#include <bit>

#include "assets/procedural.h"
#include "core/accel/accel_build.h"
#include "core/accel/structure_kinds.h"
#include "core/bvh/build/build.h"
#include "core/bvh/replay/incremental_recording.h"
#include "core/bvh/replay/insertion_replay.h"
#include "core/observer/event_names.h"
#include "core/observer/event_recorder.h"
#include "core/stepper/predict.h"
#include "core/stepper/step_explanation.h"
#include "ray_sampling.h"

using namespace accelscope;

namespace {

// The questions of a stream, each checked against its deciding event; returns how many.
template <class Next, class Check>
size_t walk(std::span<const Event> events, Next&& next, Check&& check) {
    size_t asked = 0, pos = 0;
    while (std::optional<PredictQuestion> q = next(pos)) {
        EXPECT_GE(q->answer_event, pos);
        EXPECT_LT(q->answer_event, events.size());
        EXPECT_GE(q->choices.size(), 2u) << q->question;
        EXPECT_LT(q->correct, q->choices.size());
        check(*q, events[q->answer_event]);
        pos = q->answer_event + 1;
        ++asked;
    }
    return asked;
}

}  // namespace

TEST(Predict, TheRightAnswerIsTheNextRecordedDecisionForEveryTraversal) {
    const Scene scene = make_teapot_in_stadium(3000);
    const std::vector<Ray> rays = test::random_rays(scene.bounds, 40, 3);
    for (StructureKind kind : structure_kinds()) {
        AccelBuildParams params;
        params.kind = kind;
        if (kind == StructureKind::Kdtree) params.kd.ropes = true;
        const Accel accel = build_accel(scene, params);
        for (Traversal t : traversals_of(kind)) {
            SCOPED_TRACE(std::string(structure_name(kind)) + " " + traversal_name(t));
            size_t asked = 0;
            for (const Ray& ray : rays) {
                EventRecorder rec;
                Hit hit;
                intersect_closest(accel, t, scene.triangles.data(), ray, hit, rec);
                const std::span<const Event> ev(rec.events);
                asked += walk(
                    ev, [&](size_t p) { return next_traversal_decision(ev, p, t, ray); },
                    [&](const PredictQuestion& q, const Event& e) {
                        const std::string& right = q.choices[q.correct];
                        if (e.type == EventType::KdCaseTaken)
                            EXPECT_EQ(right, kd_case_name(KdCase(e.state)));
                        else if (traversal_row(t).no_stack && e.type == EventType::NodeEnter)
                            EXPECT_EQ(right, visit_state_name(VisitState(e.state)));
                        else
                            EXPECT_EQ(right, "node " + std::to_string(e.node)) << q.question;
                    });
            }
            EXPECT_GT(asked, 0u) << "no decision on 40 rays";
        }
    }
}

TEST(Predict, WhereBhh13AndBhh15InsertANode) {
    const Scene scene = make_random_soup(800, 7);
    const BuildPrims prims = make_build_prims(scene);
    BvhBuildParams p;
    p.builder = BvhBuilder::MedianSpatial;
    const Bvh bvh = build_bvh(prims, p);
    InsertionOptParams ip;
    ip.batch_fraction = 0.05;
    ip.max_passes = 3;
    const InsertionRecording opt = record_insertion_optimisation(bvh, prims, ip, SahCost{});
    const InsertionRecording inc =
        record_incremental_build(prims, IncrementalParams{}, ip, SahCost{}, true);
    for (const InsertionRecording* r : {&opt, &inc}) {
        const std::span<const Event> ev(r->events);
        const size_t asked = walk(
            ev, [&](size_t pos) { return next_replay_decision(ev, pos); },
            [&](const PredictQuestion& q, const Event& e) {
                ASSERT_EQ(e.type, EventType::NodeInserted);
                EXPECT_EQ(q.choices[q.correct],
                          "beside node " + std::to_string(std::bit_cast<uint32_t>(e.a)));
            });
        EXPECT_GT(asked, 10u);
    }
}
