// The main menu bar: File (Open... shows the file browser, Recent, Screenshot as F12, Quit) and
// View (shows and hides each panel). The app acts on the requests it raises.
#include "ui/imgui_include.h"
#include "ui/panels.h"

namespace accelscope {

void draw_menu_bar(ExplorerState& state) {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open...", nullptr, false)) state.panel_open[kFileBrowserPanel] = true;
        if (ImGui::BeginMenu("Recent", !state.recent.empty())) {
            for (const std::string& spec : state.recent)
                if (ImGui::MenuItem(spec.c_str())) state.open_requested = spec;
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Screenshot", "F12")) state.screenshot_requested = true;
        ImGui::Separator();
        if (ImGui::MenuItem("Quit")) state.quit_requested = true;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        for (size_t i = 0; i < kPanelCount; ++i)
            ImGui::MenuItem(panel_names()[i], nullptr, &state.panel_open[i]);
        ImGui::EndMenu();
    }
    if (state.loading) {
        ImGui::Separator();
        ImGui::TextDisabled("loading %s ...", state.loading_spec.c_str());
    }
    ImGui::EndMainMenuBar();
}

}  // namespace accelscope
