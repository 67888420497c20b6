// View panel: what the 3D view shows and the camera reset (to the benchmark camera, the one the
// CPU renderer and the benchmarks use).
#include "ui/imgui_include.h"
#include "ui/panels.h"

namespace accelscope {

void draw_view_panel(ExplorerState& state) {
    if (!ImGui::Begin("View")) {
        ImGui::End();
        return;
    }
    ImGui::Checkbox("mesh", &state.view.show_mesh);
    ImGui::SameLine();
    ImGui::Checkbox("wireframe", &state.view.wireframe);
    if (ImGui::Button("Reset camera")) state.reset_camera_requested = true;
    ImGui::TextDisabled("left drag: orbit, right drag: pan");
    ImGui::TextDisabled("wheel: zoom, F12: screenshot");
    ImGui::End();
}

}  // namespace accelscope
