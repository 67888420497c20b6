#pragma once
// Key presses of the explorer's shortcuts (F12, the stepper's and replay's arrows and space),
// counted by a GLFW key callback chained in front of ImGui's. ImGui 1.86 samples a key's state
// once per frame, so a tap shorter than a frame (a quick press during a slow llvmpipe frame, or
// xdotool's press and release) never reaches ImGui::IsKeyPressed; the latch keeps every press,
// and the OS auto-repeats for the keys that step (tests/app/test_cli_view_x_input.cpp).
#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE  // the GL header is epoxy's (render/gl.h)
#endif
#include <GLFW/glfw3.h>

namespace accelscope {

class KeyLatch {
  public:
    // Installs the callback on `window` (after ImGui_ImplGlfw_InitForOpenGL, whose callback it
    // calls first). One latch per process: GLFW callbacks carry no context pointer of ours.
    static void install(GLFWwindow* window);
    // Presses of `key` since the last take (with `repeat`: auto-repeats too), then forgets them.
    static int take(int key, bool repeat);
    // Forgets every press (e.g. while a text field has the keyboard).
    static void clear();
};

}  // namespace accelscope
