#include "ui/imgui_layer.h"

#include "render/gl.h"
#include "ui/imgui_include.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#pragma GCC diagnostic pop

namespace accelscope {

ImguiLayer::ImguiLayer(GLFWwindow* window) : window_(window) {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    // No imgui.ini in whatever directory the program runs from; persistent layout belongs in the
    // user's config folder, which this slice does not manage yet.
    io.IniFilename = nullptr;
    ImGui::StyleColorsDark();
    if (window_) ImGui_ImplGlfw_InitForOpenGL(window_, /*install_callbacks=*/true);
    ImGui_ImplOpenGL3_Init("#version 430 core");
}

ImguiLayer::~ImguiLayer() {
    ImGui_ImplOpenGL3_Shutdown();
    if (window_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(context_);
}

void ImguiLayer::begin_frame(uint32_t width, uint32_t height, float delta_seconds) {
    ImGui_ImplOpenGL3_NewFrame();
    if (window_) {
        ImGui_ImplGlfw_NewFrame();
    } else {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DeltaTime = delta_seconds > 0.0f ? delta_seconds : 1.0f / 60.0f;
    }
    ImGui::NewFrame();
}

void ImguiLayer::end_frame() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace accelscope
