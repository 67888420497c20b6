// The main menu bar: File (Open... shows the file browser, Recent, Open / Save lesson, Screenshot
// as F12, Quit) and
// View (shows and hides each panel; Tab hides them all). The app acts on the commands it pushes.
#include "ui/imgui_include.h"
#include "ui/panels.h"

namespace accelscope {

float draw_menu_bar(const SceneInfo& scene, LayoutState& layout, LessonState& lesson,
                    Commands& out) {
    if (layout.hidden || !ImGui::BeginMainMenuBar()) return 0.0f;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open...", nullptr, false)) layout.set_open(PanelId::FileBrowser, true);
        if (ImGui::BeginMenu("Recent", !scene.recent.empty())) {
            for (const std::string& spec : scene.recent)
                if (ImGui::MenuItem(spec.c_str())) out.push(CommandKind::OpenScene, 0, spec);
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Open lesson...")) lesson.dialog = LessonState::Dialog::Open;
        if (ImGui::MenuItem("Save lesson...")) lesson.dialog = LessonState::Dialog::Save;
        ImGui::Separator();
        if (ImGui::MenuItem("Screenshot", "F12")) out.push(CommandKind::Screenshot);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit")) out.push(CommandKind::Quit);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        for (const PanelInfo& p : panel_infos())
            ImGui::MenuItem(p.title, nullptr, &layout.open[size_t(p.id)]);
        ImGui::Separator();
        if (ImGui::MenuItem("Hide all panels", "Tab")) layout.hidden = true;
        ImGui::EndMenu();
    }
    if (scene.loading) {
        ImGui::Separator();
        ImGui::TextDisabled("loading %s ...", scene.loading_spec.c_str());
    }
    const float height = ImGui::GetWindowSize().y;
    ImGui::EndMainMenuBar();
    return height;
}

}  // namespace accelscope
