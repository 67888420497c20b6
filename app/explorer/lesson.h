#pragma once
// A lesson (issue 19): what a teacher prepares at home and opens in class exactly as prepared,
// as a JSON file (README "Lessons"): the scene (a path relative to the lesson's folder, a
// procedural spec, or the bundled default), the structure kind and every build parameter, the
// camera, the stepper's ray (exactly: origin, direction and interval, and where it came from),
// traversal, compared traversal, any hit or closest and position, a BHH13 / BHH15 replay at its
// event, the ray-traced view, the panels and the teacher's notes on chosen steps. Opening one
// rebuilds the same structure and records the same event streams: builds and traversals are
// deterministic functions of what the file holds.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/explorer/explorer.h"
#include "core/accel/accel_params.h"
#include "core/render/camera.h"
#include "ui/lesson_notes.h"

namespace accelscope {

struct Lesson {
    static constexpr int kVersion = 1;
    std::string title;
    std::string scene;  // as the file has it; resolved by lesson_to_options
    AccelBuildParams structure;
    std::optional<Camera> camera;
    uint32_t width = 0, height = 0;  // the window it was made in (0: the viewer's own)

    struct Stepper {
        std::string source = "typed";       // what the ray was made from: pixel, secondary or typed
        uint32_t pixel_x = 0, pixel_y = 0;  // source pixel: the 3D view's pixel
        Ray ray;
        Traversal traversal = Traversal::Stackless;
        std::optional<Traversal> compare;
        bool any_hit = false;
        size_t position = 0;
    };
    std::optional<Stepper> stepper;
    struct Replay {
        RecordingKind source = RecordingKind::Optimisation;
        size_t position = 0;
    };
    std::optional<Replay> replay;
    std::optional<RenderMode> raytrace;
    std::string tracer;
    std::vector<std::pair<std::string, bool>> panels;  // panel title, open
    bool hide_panels = false;
    std::optional<float> left, right, bottom;  // the docked regions' sizes in pixels
    std::vector<LessonNote> notes;
};

// Reads a lesson file. On failure: nothing, and `error` names the file and the field
// ("lesson.json: structure.params.max_leaf = 0 is outside the valid range [1, 1048576]").
std::optional<Lesson> read_lesson(const std::filesystem::path& file, std::string& error);
// Writes it (the scene path made relative to the file's folder); an error message or "".
std::string write_lesson(const std::filesystem::path& file, Lesson lesson);

// The explorer's start options for the lesson, over `base` (the window, headless, screenshot
// and other run options stay). An error names the field: a scene that does not exist.
std::string lesson_to_options(const Lesson& lesson, const std::filesystem::path& file,
                              ExplorerOptions& options);

}  // namespace accelscope
