// Lessons (issue 19, app/explorer/lesson.h): `view ... --save-lesson FILE` writes the state the
// options set up; `view --lesson FILE` opens it again with the same structure (its figures), the
// same ray and the same event streams (their checksums), at the same position, and saving it again
// writes the same file; a BHH13 replay is kept at its event; the teacher's notes survive; a
// missing scene or a bad field is a usage error naming the field; every kind's parameters go
// through the file and back unchanged.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "app/cli/cli_params.h"
#include "app/explorer/lesson.h"
#include "cli_runner.h"
#include "core/accel/structure_kinds.h"
#include "core/bvh/build/bvh_param_table.h"

using namespace accelscope;
using namespace accelscope::test;

namespace {

std::string line_of(const std::string& out, const std::string& prefix) {
    const size_t at = out.find("\n" + prefix);
    if (at == std::string::npos) return {};
    return out.substr(at + 1, out.find('\n', at + 1) - at - 1);
}

std::string text_of(const std::filesystem::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write(const std::filesystem::path& p, const nlohmann::json& j) {
    std::ofstream(p) << j.dump(2);
}

}  // namespace

TEST(CliLesson, SavedAndReopenedGivesTheSameStructureEventsAndPosition) {
    const TempDir dir;
    for (const char* setup :
         {"--max-leaf 2 --kt 1.5 --stepper-traversal stack --stepper-compare stackless",
          "--structure kdtree --stepper-traversal recursive --stepper-compare ropes "
          "--stepper-any-hit",
          "--structure grid --stepper-traversal dda"}) {
        SCOPED_TRACE(setup);
        const auto first = dir / "a.json", again = dir / "b.json";
        const RunResult a = run_accelscope(
            std::string(
                "view procedural:teapot-stadium:3000 --no-settings --width 1280 --height 800 "
                "--stepper-pixel 640,400 --stepper-position 9 ") +
            setup + " --save-lesson " + quoted(first));
        ASSERT_EQ(a.exit_code, 0) << a.output;
        EXPECT_NE(a.output.find("lesson     written to"), std::string::npos) << a.output;
        const std::string rec = line_of(a.output, "recording  ");
        ASSERT_FALSE(rec.empty()) << a.output;
        const RunResult b = run_accelscope("view --no-settings --lesson " + quoted(first) +
                                           " --save-lesson " + quoted(again));
        ASSERT_EQ(b.exit_code, 0) << b.output;
        EXPECT_EQ(line_of(b.output, "recording  "), rec) << "the same ray and event streams";
        EXPECT_EQ(line_of(b.output, "stepper    "), line_of(a.output, "stepper    "))
            << "the same position";
        // The structure: its figures (nodes, depth) as the first run printed them.
        const std::regex built(R"( built in [0-9.]+ s)");
        EXPECT_EQ(std::regex_replace(line_of(b.output, "view       "), built, ""),
                  std::regex_replace(line_of(a.output, "view       "), built, ""));
        EXPECT_EQ(text_of(again), text_of(first)) << "saved again: the same lesson";
        const nlohmann::json j = read_json(first);
        EXPECT_EQ(j["accelscope_lesson"], 1);
        EXPECT_EQ(j["stepper"]["source"], "pixel");
        EXPECT_EQ(j["stepper"]["position"], 9);
        EXPECT_EQ(j["scene"], "procedural:teapot-stadium:3000");
    }
}

TEST(CliLesson, AReplayAndNotesAreKept) {
    const TempDir dir;
    const auto first = dir / "r.json", again = dir / "r2.json";
    const RunResult a = run_accelscope(
        "view procedural:sphere:2000 --no-settings --builder sweep-sah "
        "--replay --replay-position 3 --save-lesson " +
        quoted(first));
    ASSERT_EQ(a.exit_code, 0) << a.output;
    nlohmann::json j = read_json(first);
    EXPECT_EQ(j["replay"]["source"], "optimisation");
    EXPECT_EQ(j["replay"]["position"], 3);
    j["notes"] = {{{"on", "replay"}, {"position", 3}, {"text", "the first re-insertion"}},
                  {{"on", "stepper"}, {"position", 0}, {"text", "no ray yet"}}};
    write(first, j);
    const RunResult b = run_accelscope("view --no-settings --lesson " + quoted(first) +
                                       " --save-lesson " + quoted(again));
    ASSERT_EQ(b.exit_code, 0) << b.output;
    EXPECT_EQ(line_of(b.output, "replay     "), line_of(a.output, "replay     "));
    const nlohmann::json k = read_json(again);
    EXPECT_EQ(k["notes"], j["notes"]);
    EXPECT_EQ(k["replay"], j["replay"]);
}

TEST(CliLesson, ABadFieldOrAMissingSceneIsNamed) {
    const TempDir dir;
    const auto good = dir / "good.json";
    ASSERT_EQ(
        run_accelscope("view --no-settings --stepper-pixel 600,400 --save-lesson " + quoted(good))
            .exit_code,
        0);
    const nlohmann::json base = read_json(good);
    const auto bad = [&](const std::function<void(nlohmann::json&)>& edit,
                         const std::string& says) {
        nlohmann::json j = base;
        edit(j);
        write(dir / "bad.json", j);
        const RunResult r =
            run_accelscope("view --no-settings --headless --lesson " + quoted(dir / "bad.json"));
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find(says), std::string::npos) << says << "\n" << r.output;
    };
    bad([](auto& j) { j["scene"] = "no/such.obj"; }, "scene: ");
    bad([](auto& j) { j["scene"] = "no/such.obj"; }, "does not exist");
    bad([](auto& j) { j["structure"]["params"]["max_leaf"] = 0; }, "max-leaf = 0 is outside");
    bad([](auto& j) { j["structure"]["params"]["bins"] = "many"; },
        "structure.params.bins: is not a non-negative integer");
    bad([](auto& j) { j["structure"]["params"]["insertion"]["bogus"] = 1; },
        "structure.params.insertion.bogus: is not a parameter");
    bad([](auto& j) { j["structure"]["kind"] = "octree"; }, "structure.kind: 'octree'");
    bad([](auto& j) { j["stepper"]["traversal"] = "zigzag"; }, "stepper.traversal: 'zigzag'");
    bad(
        [](auto& j) {
            j["stepper"]["ray"]["direction"] = {0, 0, 0};
        },
        "stepper.ray.direction: is zero");
    bad([](auto& j) { j["camera"]["vfov_degrees"] = 200; }, "camera.vfov_degrees");
    bad([](auto& j) { j["panels"]["open"]["Teapot"] = true; },
        "panels.open.Teapot: is not a panel");
    bad(
        [](auto& j) {
            j["notes"] = {{{"on", "stepper"}, {"text", "x"}}};
        },
        "notes[0].position: is missing");
    bad([](auto& j) { j.erase("accelscope_lesson"); }, "not a lesson file");
    std::ofstream(dir / "bad.json") << "{ \"accelscope_lesson\": ";
    const RunResult r =
        run_accelscope("view --no-settings --headless --lesson " + quoted(dir / "bad.json"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("not JSON"), std::string::npos) << r.output;
    const RunResult both = run_accelscope("view procedural:sphere --lesson " + quoted(good));
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_NE(both.output.find("the scene comes from the lesson"), std::string::npos);
}

// The scene path is kept relative to the lesson's folder, so a lesson folder can be moved.
TEST(CliLesson, TheSceneIsRelativeToTheLessonAndTheBundledLessonOpens) {
    const TempDir dir;
    std::filesystem::create_directories(dir / "class/scenes");
    {
        std::ofstream obj(dir / "class/scenes/tri.obj");
        obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\n";
    }
    const auto lesson = dir / "class/lesson.json";
    ASSERT_EQ(run_accelscope("view " + quoted(dir / "class/scenes/tri.obj") +
                             " --no-settings --save-lesson " + quoted(lesson))
                  .exit_code,
              0);
    EXPECT_EQ(read_json(lesson)["scene"], "scenes/tri.obj");
    std::filesystem::rename(dir / "class", dir / "moved");
    const RunResult r = run_accelscope("view --no-settings --headless --lesson " +
                                       quoted(dir / "moved/lesson.json"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("3 triangles"), std::string::npos) << r.output;
    const RunResult bundled =
        run_accelscope("view --no-settings --headless --lesson " ACCELSCOPE_SOURCE_DIR
                       "/docs/lessons/stack-vs-stackless.json");
    ASSERT_EQ(bundled.exit_code, 0) << bundled.output;
    EXPECT_NE(bundled.output.find("compare    stack vs stackless"), std::string::npos)
        << bundled.output;
}

TEST(LessonParams, EveryKindsParametersGoThroughTheFileUnchanged) {
    for (StructureKind k : structure_kinds()) {
        SCOPED_TRACE(structure_name(k));
        AccelBuildParams p;
        p.kind = k;
        const bool bvh = built_by_bvh_builder(k);
        const std::span<const ParamSection> sections =
            bvh ? bvh_param_sections() : adapter_of(k).param_sections();
        void* owner = bvh ? static_cast<void*>(&p.bvh) : adapter_of(k).settings(p);
        // Every number row one step off its default (within range), every bool flipped.
        for (const ParamSection& s : sections)
            for (const ParamRow& row : s.rows) {
                void* o = section_owner(s, owner);
                if (row.type == ParamType::Bool)
                    set_param_value(row, o, 1.0 - param_value(row, o));
                else if (row.type != ParamType::Choice && param_value(row, o) + 1 <= row.hi)
                    set_param_value(
                        row, o,
                        param_value(row, o) +
                            (row.type == ParamType::Float || row.type == ParamType::Double ? 0.25
                                                                                           : 1.0));
            }
        const nlohmann::json j = params_json_all(sections, owner);
        AccelBuildParams q;
        q.kind = k;
        void* back = bvh ? static_cast<void*>(&q.bvh) : adapter_of(k).settings(q);
        ASSERT_EQ(params_from_json(sections, back, j, "p"), "");
        EXPECT_TRUE(same_params(sections, owner, back, false));
        EXPECT_EQ(params_json_all(sections, back), j);
    }
}
