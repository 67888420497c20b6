// `accelscope trace`: the event stream of one ray as text and JSON, its summary equal to the
// events counted by type, the hit equal to brute force for the same camera ray, the stack-less
// and axis-ordered stack traversals showing the same box and primitive tests; usage errors name
// the option and exit 2. Also `--traversal` of `bench` and `render`.
#include <gtest/gtest.h>

#include <map>

#include "assets/load_scene.h"
#include "cli_runner.h"
#include "core/brute_force.h"
#include "core/render/camera.h"

using namespace accelscope;
using namespace accelscope::test;

namespace {

const char* kScene = "procedural:soup:2000";
const char* kTraversals[] = {"stack", "stack-axis", "stackless"};

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

nlohmann::json run_trace_json(const std::string& extra, const TempDir& dir,
                              std::string* text = nullptr) {
    const auto out = dir / "out.json";
    std::filesystem::remove(out);
    const auto r = run_accelscope(args("trace", kScene, extra, "--json", quoted(out)));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    if (text) *text = r.output;
    return read_json(out);
}

// The summary counters equal the number of events of each type; indices run 0..n-1 and "step"
// counts the node_enter events so far.
void expect_consistent(const nlohmann::json& j, const std::string& text) {
    ASSERT_TRUE(j.contains("events") && j.contains("summary")) << j.dump();
    const auto& ev = j["events"];
    const auto& s = j["summary"];
    std::map<std::string, uint64_t> n;
    uint64_t step = 0;
    for (size_t i = 0; i < ev.size(); ++i) {
        const std::string type = ev[i]["type"];
        ++n[type];
        step += type == "node_enter";
        EXPECT_EQ(ev[i]["index"].get<size_t>(), i);
        EXPECT_EQ(ev[i]["step"].get<uint64_t>(), step);
    }
    EXPECT_EQ(s["events"].get<size_t>(), ev.size());
    EXPECT_EQ(s["steps"].get<uint64_t>(), n["node_enter"]);
    EXPECT_EQ(s["box_tests"].get<uint64_t>(), n["box_test"]);
    EXPECT_EQ(s["prim_tests"].get<uint64_t>(), n["prim_test"]);
    EXPECT_EQ(s["leaves"].get<uint64_t>(), n["leaf_visit"]);
    EXPECT_EQ(s["stack_pushes"].get<uint64_t>(), n["stack_push"]);
    EXPECT_EQ(s["stack_pops"].get<uint64_t>(), n["stack_pop"]);
    // The text lists the same events, one line each, with the same type names.
    size_t lines = 0;
    for (const auto& [type, count] : n) {
        size_t pos = 0, found = 0;
        while ((pos = text.find("  " + type + " ", pos)) != std::string::npos) ++found, ++pos;
        EXPECT_EQ(found, count) << type;
        lines += found;
    }
    EXPECT_EQ(lines, ev.size());
    EXPECT_TRUE(contains(text, "summary")) << text;
}

// The (node, hit) box tests and (prim, hit) primitive tests of a stream, in order.
std::vector<std::string> test_sequence(const nlohmann::json& j) {
    std::vector<std::string> seq;
    for (const auto& e : j["events"]) {
        if (e["type"] == "box_test")
            seq.push_back("box " + e["node"].dump() + " " + e["hit"].dump());
        if (e["type"] == "prim_test")
            seq.push_back("prim " + e["prim"].dump() + " " + e["hit"].dump());
    }
    return seq;
}

TEST(CliTrace, PixelEventsMatchSummaryForEveryTraversal) {
    TempDir dir;
    for (const char* pixel : {"10,10", "32,24"}) {
        std::map<std::string, nlohmann::json> by_traversal;
        for (const char* t : kTraversals) {
            SCOPED_TRACE(std::string(pixel) + " " + t);
            std::string text;
            const auto j = run_trace_json(
                args("--pixel", pixel, "--width 64 --height 48 --traversal", t), dir, &text);
            expect_consistent(j, text);
            EXPECT_EQ(j["traversal"], t);
            EXPECT_EQ(j["pixel"]["width"], 64);
            ASSERT_FALSE(j["events"].empty());
            if (std::string(t) != "stack") {  // the distance-ordered one enters after the root test
                EXPECT_EQ(j["events"][0]["type"], "node_enter");
                EXPECT_EQ(j["events"][0]["state"], "root");
            }
            by_traversal[t] = j;
        }
        // Same hit everywhere; stack-less repeats the stack-axis tests exactly (HDW11).
        const auto& st = by_traversal["stack"]["summary"];
        for (const char* t : {"stack-axis", "stackless"}) {
            EXPECT_EQ(by_traversal[t]["summary"]["hit"], st["hit"]) << t;
            EXPECT_EQ(by_traversal[t]["summary"]["prim"], st["prim"]) << t;
            EXPECT_EQ(by_traversal[t]["summary"]["t"], st["t"]) << t;
        }
        EXPECT_EQ(test_sequence(by_traversal["stack-axis"]),
                  test_sequence(by_traversal["stackless"]));
        EXPECT_GE(by_traversal["stackless"]["summary"]["steps"].get<uint64_t>(),
                  by_traversal["stack-axis"]["summary"]["steps"].get<uint64_t>());
        EXPECT_EQ(by_traversal["stackless"]["summary"]["stack_pushes"], 0);
    }
}

TEST(CliTrace, PixelRayIsTheBenchmarkCameraRayAndHitsLikeBruteForce) {
    TempDir dir;
    const auto j =
        run_trace_json("--pixel 32,24 --width 64 --height 48 --traversal stackless", dir);
    const auto loaded = load_scene(kScene);
    ASSERT_TRUE(loaded) << loaded.error;
    const Ray ray = Camera::benchmark(loaded.scene->bounds).primary_ray(32, 24, 64, 48);
    for (int a = 0; a < 3; ++a) {
        EXPECT_FLOAT_EQ(j["ray"]["origin"][a].get<float>(), ray.origin[a]);
        EXPECT_FLOAT_EQ(j["ray"]["dir"][a].get<float>(), ray.dir[a]);
    }
    Hit ref;
    ASSERT_TRUE(brute_force_closest(*loaded.scene, ray, ref)) << "pick a pixel that hits";
    EXPECT_EQ(j["summary"]["hit"], true);
    EXPECT_EQ(j["summary"]["prim"].get<uint32_t>(), ref.prim);
    EXPECT_FLOAT_EQ(j["summary"]["t"].get<float>(), ref.t);
}

TEST(CliTrace, RayClosestAndAnyHit) {
    TempDir dir;
    const auto loaded = load_scene(kScene);
    ASSERT_TRUE(loaded) << loaded.error;
    // From outside the scene box towards its centre (the soup fills the box).
    const Aabb& b = loaded.scene->bounds;
    const glm::vec3 o = b.min - b.extent() * 0.5f, d = b.center() - o;
    const std::string ray = std::to_string(o.x) + "," + std::to_string(o.y) + "," +
                            std::to_string(o.z) + "," + std::to_string(d.x) + "," +
                            std::to_string(d.y) + "," + std::to_string(d.z);
    for (const char* t : kTraversals) {
        for (const char* any : {"", "--any-hit"}) {
            SCOPED_TRACE(std::string(t) + " " + any);
            std::string text;
            const auto j = run_trace_json(args("--ray", ray, "--traversal", t, any), dir, &text);
            expect_consistent(j, text);
            EXPECT_EQ(j["any_hit"], std::string(any) == "--any-hit");
            EXPECT_EQ(j["summary"]["hit"], true) << text;
            EXPECT_EQ(j["ray"]["tmax"], nullptr);
            if (std::string(any) == "--any-hit") {
                // The traversal stopped at the primitive it reports.
                const auto& last = j["events"].back();
                EXPECT_EQ(last["type"], "prim_test");
                EXPECT_EQ(last["hit"], true);
                EXPECT_EQ(last["prim"], j["summary"]["prim"]);
            }
        }
    }
}

TEST(CliTrace, UsageErrorsNameTheOptionAndExit2) {
    struct Case {
        const char* args;
        const char* expect;
    };
    for (const Case& c : {
             Case{"--pixel '10;10'", "--pixel"},
             Case{"--pixel 1,2,3", "--pixel"},
             Case{"--pixel -1,3", "--pixel"},
             Case{"--pixel 64,0 --width 64 --height 48", "outside the 64 x 48 image"},
             Case{"--pixel 0,48 --width 64 --height 48", "outside the 64 x 48 image"},
             Case{"--ray 0,0,0,0,0,0", "--ray: the direction (0, 0, 0) is zero"},
             Case{"--ray 1,2,3", "--ray"},
             Case{"--ray 0,0,0,1,x,0", "--ray"},
             Case{"--ray 0,0,0,inf,1,0", "not finite"},
             Case{"", "--pixel X,Y or --ray"},
             Case{"--pixel 1,1 --ray 0,0,0,1,0,0", "excludes"},
             Case{"--ray 0,0,0,1,0,0 --traversal depth-first", "--traversal"},
             Case{"--ray 0,0,0,1,0,0 --width 10", "--width"},
         }) {
        SCOPED_TRACE(c.args);
        const auto r = run_accelscope(args("trace", kScene, c.args));
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_TRUE(contains(r.output, c.expect)) << r.output;
    }
}

// `bench --traversal`: same hits and checksum for every traversal, the chosen name echoed, the
// counting pass done with the chosen traversal (stack-less: same box tests as stack-axis, more
// steps). `render --traversal` is accepted and reported.
TEST(CliTraversalOption, BenchCountsWithTheChosenTraversal) {
    TempDir dir;
    std::map<std::string, nlohmann::json> by;
    for (const char* t : kTraversals) {
        const auto out = dir / (std::string(t) + ".json");
        const auto r =
            run_accelscope(args("bench", kScene, "--width 64 --height 48 --repeat 1 --traversal", t,
                                "--json", quoted(out)));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        by[t] = read_json(out);
        EXPECT_EQ(by[t]["traversal"], t);
        EXPECT_TRUE(by[t].contains("steps_per_ray"));
    }
    for (const char* t : {"stack-axis", "stackless"}) {
        EXPECT_EQ(by[t]["hits"], by["stack"]["hits"]) << t;
        EXPECT_EQ(by[t]["checksum_t"], by["stack"]["checksum_t"]) << t;
    }
    EXPECT_EQ(by["stackless"]["box_tests_per_ray"], by["stack-axis"]["box_tests_per_ray"]);
    EXPECT_EQ(by["stackless"]["prim_tests_per_ray"], by["stack-axis"]["prim_tests_per_ray"]);
    EXPECT_GT(by["stackless"]["steps_per_ray"].get<double>(),
              by["stack-axis"]["steps_per_ray"].get<double>());
    EXPECT_NE(by["stack"]["box_tests_per_ray"], by["stack-axis"]["box_tests_per_ray"]);

    const auto bad = run_accelscope(args("bench", kScene, "--traversal nope"));
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_TRUE(contains(bad.output, "--traversal")) << bad.output;
}

TEST(CliTraversalOption, RenderAcceptsTraversal) {
    TempDir dir;
    const auto r = run_accelscope(args("render", kScene, "--width 32 --height 24 --traversal",
                                       "stackless --out", quoted(dir / "img.png")));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "stackless traversal")) << r.output;
    const auto bad =
        run_accelscope(args("render", kScene, "--traversal nope --out", quoted(dir / "bad.png")));
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_TRUE(contains(bad.output, "--traversal")) << bad.output;
}

}  // namespace
