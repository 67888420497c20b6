#pragma once
// Dear ImGui set up on the current GL context: with the GLFW backend for a window (input through
// GLFW callbacks), or with no platform backend for headless runs, where the display size and the
// frame delta are set by hand (the OpenGL3 backend then renders into the bound FBO).
#include <cstdint>

struct GLFWwindow;
struct ImGuiContext;

namespace accelscope {

class ImguiLayer {
  public:
    explicit ImguiLayer(GLFWwindow* window /* nullptr: headless */);
    ~ImguiLayer();
    ImguiLayer(const ImguiLayer&) = delete;
    ImguiLayer& operator=(const ImguiLayer&) = delete;

    // Starts a UI frame of width x height pixels (headless: used as the display size).
    void begin_frame(uint32_t width, uint32_t height, float delta_seconds);
    // Renders the frame's draw lists into the bound framebuffer.
    void end_frame();

  private:
    GLFWwindow* window_;
    ImGuiContext* context_;
};

}  // namespace accelscope
