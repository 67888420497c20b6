// `accelscope info`: the printed report and its JSON agree with the scene loaded in-process.
#include <gtest/gtest.h>

#include "assets/load_scene.h"
#include "cli_runner.h"
#include "shared_scenes.h"

using namespace accelscope;
using namespace accelscope::test;

TEST(CliInfo, ProceduralSoupJsonMatchesTheLibrary) {
    TempDir dir;
    const auto r =
        run_accelscope(args("info procedural:soup:1000 --json", quoted(dir / "info.json")));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("triangles"), std::string::npos) << r.output;

    const auto scene = load_scene("procedural:soup:1000");
    ASSERT_TRUE(scene.scene) << scene.error;
    const auto j = read_json(dir / "info.json");
    for (const char* key : {"scene", "triangles", "meshes", "instances", "bounds", "load_seconds",
                            "dropped_nonfinite", "dropped_degenerate", "warnings"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["scene"], "procedural:soup:1000");
    EXPECT_EQ(j["triangles"].get<size_t>(), scene.scene->size());
    EXPECT_EQ(j["triangles"].get<uint64_t>() + j["dropped_nonfinite"].get<uint64_t>() +
                  j["dropped_degenerate"].get<uint64_t>(),
              1000u);
    EXPECT_EQ(j["meshes"].get<size_t>(), scene.scene->meshes.size());
    EXPECT_EQ(j["instances"].get<size_t>(), scene.scene->instances.size());
    for (int a = 0; a < 3; ++a) {
        EXPECT_FLOAT_EQ(j["bounds"]["min"][a].get<float>(), scene.scene->bounds.min[a]);
        EXPECT_FLOAT_EQ(j["bounds"]["max"][a].get<float>(), scene.scene->bounds.max[a]);
    }
    EXPECT_GE(j["load_seconds"].get<double>(), 0.0);
}

TEST(CliInfo, DefaultSceneWhenNoSceneIsGiven) {
    TempDir dir;
    const auto r = run_accelscope(args("info --json", quoted(dir / "info.json")));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = read_json(dir / "info.json");
    EXPECT_EQ(j["scene"], "default");
    EXPECT_GT(j["triangles"].get<uint64_t>(), 0u);
}

TEST(CliInfo, SharedSponzaObj) {
    const auto path = shared_scene("architectural/dabrovic-sponza/sponza.obj");
    ACCELSCOPE_REQUIRE_SHARED_SCENE(path);
    TempDir dir;
    const auto r = run_accelscope(args("info", quoted(path), "--json", quoted(dir / "info.json")));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = read_json(dir / "info.json");
    EXPECT_GT(j["triangles"].get<uint64_t>(), 60000u);
    EXPECT_GE(j["meshes"].get<uint64_t>(), 1u);
}
