#pragma once
// A lesson's notes (app/explorer/lesson.h, issue 19): the teacher's text attached to chosen steps
// of the stepper or the replay, shown beside the built-in explanation when the step is reached.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace accelscope {

struct LessonNote {
    enum class On : uint8_t { Stepper, Replay } on = On::Stepper;
    size_t position = 0;  // the stepper's position (events, or tests side by side), the replay's
    std::string text;
    friend bool operator==(const LessonNote&, const LessonNote&) = default;
};

// The note at this position, or null.
inline const LessonNote* note_at(const std::vector<LessonNote>& notes, LessonNote::On on,
                                 size_t position) {
    for (const LessonNote& n : notes)
        if (n.on == on && n.position == position) return &n;
    return nullptr;
}

}  // namespace accelscope

namespace accelscope {

// The lesson open in the explorer (File > Open / Save lesson, ui/lesson_panel.cpp): its file, its
// title and notes, and what the dialogs and the note editor are typing.
struct LessonState {
    std::string file;  // the lesson last opened or saved ("" none)
    std::string title;
    std::vector<LessonNote> notes;
    enum class Dialog : uint8_t { None, Open, Save } dialog = Dialog::None;
    std::string path_input = "lesson.json";
    std::string note_input;
};

}  // namespace accelscope
