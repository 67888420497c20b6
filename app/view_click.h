#pragma once
// A left click on the 3D view: press and release without dragging, not over a panel.
#include <cstdint>

#include "ui/imgui_include.h"

namespace accelscope {

// The clicked pixel of a width x height view (framebuffer pixels, y = 0 at the top), when this
// frame completed a click; false otherwise.
inline bool view_clicked(uint32_t width, uint32_t height, uint32_t& x, uint32_t& y) {
    constexpr float kClickSlopPixels =
        4.0f;  // a press moved further than this is an orbit, not a click
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse || !ImGui::IsMouseReleased(ImGuiMouseButton_Left)) return false;
    if (io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] > kClickSlopPixels * kClickSlopPixels)
        return false;
    // Mouse positions are in window coordinates; the view is drawn in framebuffer pixels.
    const float px = io.MousePos.x * io.DisplayFramebufferScale.x;
    const float py = io.MousePos.y * io.DisplayFramebufferScale.y;
    if (px < 0.0f || py < 0.0f || px >= float(width) || py >= float(height)) return false;
    x = uint32_t(px);
    y = uint32_t(py);
    return true;
}

}  // namespace accelscope
