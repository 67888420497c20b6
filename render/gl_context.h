#pragma once
// OpenGL contexts: a GLFW window (the explorer) and an EGL surfaceless context (headless runs and
// tests, no X server needed). Both ask for 4.5 core and fall back to 4.3 core, the minimum the
// shaders need. Creation errors are values: a message saying what was missing.
#include <cstdint>
#include <memory>
#include <string>

struct GLFWwindow;

namespace accelscope {

struct GlContextOptions {
    uint32_t width = 1280, height = 800;
    bool debug = true;  // a debug context, so KHR_debug reports every error (see gl_debug.h)
    bool vsync = true;  // window only
    std::string title = "accelscope";
};

// The GL version string of the current context, e.g. "4.5 (Core Profile) Mesa 22.3.6".
std::string current_gl_version();

class WindowContext {
  public:
    // Needs a display (X11 under GLFW 3.3). On failure returns nullptr and sets error.
    static std::unique_ptr<WindowContext> create(const GlContextOptions& options,
                                                 std::string& error);
    ~WindowContext();
    WindowContext(const WindowContext&) = delete;
    WindowContext& operator=(const WindowContext&) = delete;

    GLFWwindow* window() const { return window_; }
    void make_current();
    bool should_close() const;
    void poll_events();
    void swap_buffers();
    // Size of the default framebuffer in pixels (may differ from the window size on HiDPI screens).
    void framebuffer_size(uint32_t& width, uint32_t& height) const;

  private:
    WindowContext() = default;
    GLFWwindow* window_ = nullptr;
};

class HeadlessContext {
  public:
    // EGL with EGL_MESA_platform_surfaceless and a config-less context made current with no
    // surface: render into an OffscreenTarget. On failure returns nullptr and sets error.
    static std::unique_ptr<HeadlessContext> create(const GlContextOptions& options,
                                                   std::string& error);
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void make_current();

  private:
    HeadlessContext() = default;
    void* display_ =
        nullptr;  // EGLDisplay and EGLContext, kept opaque so users need no EGL headers
    void* context_ = nullptr;
};

}  // namespace accelscope
