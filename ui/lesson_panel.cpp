// Lessons in the explorer (issue 19, app/explorer/lesson.h): File > Open / Save lesson's path
// dialog, and the teacher's notes: shown under the built-in explanation when their step is
// reached, attached to the current step or removed here.
#include <algorithm>

#include "ui/imgui_include.h"
#include "ui/panels.h"

namespace accelscope {

void draw_lesson_dialog(LessonState& lesson, Commands& out) {
    if (lesson.dialog == LessonState::Dialog::None) return;
    const bool open = lesson.dialog == LessonState::Dialog::Open;
    const char* title = open ? "Open lesson" : "Save lesson";
    ImGui::OpenPopup(title);
    if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted(open ? "a lesson file (JSON, README \"Lessons\"):"
                                : "the scene, structure, camera, stepper ray and position, replay,"
                                  "\nview, panels and notes, to this file:");
    if (!lesson.file.empty()) ImGui::TextDisabled("current lesson: %s", lesson.file.c_str());
    ImGui::SetNextItemWidth(420.0f);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();  // type the path at once
    // Focused and all selected when the dialog appears: what is typed replaces the last path.
    const bool enter =
        ImGui::InputText("##lesson path", &lesson.path_input,
                         ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    if (!open) {
        ImGui::SetNextItemWidth(420.0f);
        ImGui::InputText("title", &lesson.title);
    }
    const bool go = ImGui::Button(open ? "Open" : "Save") || enter;
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel");
    if (go && !lesson.path_input.empty())
        out.push(open ? CommandKind::OpenLesson : CommandKind::SaveLesson, 0, lesson.path_input);
    if ((go && !lesson.path_input.empty()) || cancel) {
        lesson.dialog = LessonState::Dialog::None;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void draw_lesson_note(LessonState& lesson, LessonNote::On on, size_t position) {
    ImGui::Separator();
    const auto it =
        std::find_if(lesson.notes.begin(), lesson.notes.end(),
                     [&](const LessonNote& n) { return n.on == on && n.position == position; });
    if (it != lesson.notes.end()) {
        ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.35f, 1.0f),
                           "teacher's note (step %zu):", position);
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted(it->text.c_str());
        ImGui::PopTextWrapPos();
        if (ImGui::SmallButton("remove note")) lesson.notes.erase(it);
        return;
    }
    size_t count = 0;
    for (const LessonNote& n : lesson.notes) count += n.on == on;
    ImGui::SetNextItemWidth(-80.0f);
    const bool enter =
        ImGui::InputText("##note", &lesson.note_input, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("add note") || enter) && !lesson.note_input.empty()) {
        lesson.notes.push_back({on, position, lesson.note_input});
        lesson.note_input.clear();
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "attach this text to step %zu: shown here when the step is reached, "
            "saved with File > Save lesson",
            position);
    if (count) ImGui::TextDisabled("%zu notes on other steps", count);
}

}  // namespace accelscope
