#include "render/gl_context.h"

#include <epoxy/egl.h>

#include "render/gl.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstring>
#include <utility>

namespace accelscope {

namespace {

// The versions to try, best first: llvmpipe gives 4.5 core (4.6 fails); 4.3 is the shaders'
// minimum.
constexpr std::pair<int, int> kGlVersions[] = {{4, 5}, {4, 3}};

std::string g_glfw_error;  // GLFW reports errors through a callback; keep the last for messages

void on_glfw_error(int, const char* description) { g_glfw_error = description ? description : ""; }

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

}  // namespace

std::string current_gl_version() {
    const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return v ? v : "unknown";
}

// --- window -------------------------------------------------------------------------------------

std::unique_ptr<WindowContext> WindowContext::create(const GlContextOptions& o,
                                                     std::string& error) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
        error = "cannot initialise GLFW: " + g_glfw_error;
        return nullptr;
    }
    std::unique_ptr<WindowContext> ctx(new WindowContext());
    for (const auto& [major, minor] : kGlVersions) {
        glfwDefaultWindowHints();
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, major);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, minor);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, o.debug ? GLFW_TRUE : GLFW_FALSE);
        ctx->window_ =
            glfwCreateWindow(int(o.width), int(o.height), o.title.c_str(), nullptr, nullptr);
        if (ctx->window_) break;
    }
    if (!ctx->window_) {
        error = "cannot create an OpenGL 4.3+ core window: " + g_glfw_error;
        return nullptr;  // the destructor terminates GLFW
    }
    glfwMakeContextCurrent(ctx->window_);
    glfwSwapInterval(o.vsync ? 1 : 0);
    return ctx;
}

WindowContext::~WindowContext() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

void WindowContext::make_current() { glfwMakeContextCurrent(window_); }
bool WindowContext::should_close() const { return glfwWindowShouldClose(window_); }
void WindowContext::poll_events() { glfwPollEvents(); }
void WindowContext::swap_buffers() { glfwSwapBuffers(window_); }

void WindowContext::framebuffer_size(uint32_t& width, uint32_t& height) const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    width = uint32_t(w > 0 ? w : 0);
    height = uint32_t(h > 0 ? h : 0);
}

// --- EGL surfaceless ----------------------------------------------------------------------------

std::unique_ptr<HeadlessContext> HeadlessContext::create(const GlContextOptions& o,
                                                         std::string& error) {
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless") ||
        !has_extension(client_ext, "EGL_EXT_platform_base")) {
        error = "EGL_MESA_platform_surfaceless is not available (needs Mesa's EGL)";
        return nullptr;
    }
    EGLDisplay dpy =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) {
        error = "cannot initialise the EGL surfaceless display";
        return nullptr;
    }
    std::unique_ptr<HeadlessContext> ctx(new HeadlessContext());
    ctx->display_ = dpy;
    const char* dpy_ext = eglQueryString(dpy, EGL_EXTENSIONS);
    if (!has_extension(dpy_ext, "EGL_KHR_no_config_context") &&
        !has_extension(dpy_ext, "EGL_MESA_configless_context")) {
        error = "EGL display lacks EGL_KHR_no_config_context";
        return nullptr;
    }
    if (!has_extension(dpy_ext, "EGL_KHR_surfaceless_context")) {
        error = "EGL display lacks EGL_KHR_surfaceless_context";
        return nullptr;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        error = "EGL cannot bind the desktop OpenGL API";
        return nullptr;
    }
    EGLContext context = EGL_NO_CONTEXT;
    for (const auto& [gl_major, gl_minor] : kGlVersions) {
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  gl_major,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  gl_minor,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_CONTEXT_OPENGL_DEBUG,
                                  o.debug ? EGL_TRUE : EGL_FALSE,
                                  EGL_NONE};
        context = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        if (context != EGL_NO_CONTEXT) break;
    }
    if (context == EGL_NO_CONTEXT) {
        error = "cannot create an OpenGL 4.3+ core context with EGL";
        return nullptr;
    }
    ctx->context_ = context;
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        error = "cannot make the EGL context current without a surface";
        return nullptr;
    }
    return ctx;
}

HeadlessContext::~HeadlessContext() {
    if (!display_) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

void HeadlessContext::make_current() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
}

}  // namespace accelscope
