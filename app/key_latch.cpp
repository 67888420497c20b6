#include "app/key_latch.h"

#include <array>

namespace accelscope {

namespace {

constexpr int kKeys = GLFW_KEY_LAST + 1;
std::array<int, kKeys> g_presses{}, g_repeats{};
GLFWkeyfun g_previous = nullptr;

void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
    if (g_previous) g_previous(window, key, scancode, action, mods);  // ImGui's
    if (key < 0 || key >= kKeys) return;
    if (action == GLFW_PRESS) ++g_presses[size_t(key)];
    if (action == GLFW_REPEAT) ++g_repeats[size_t(key)];
}

}  // namespace

void KeyLatch::install(GLFWwindow* window) {
    GLFWkeyfun previous = glfwSetKeyCallback(window, on_key);
    if (previous != on_key) g_previous = previous;
    clear();
}

int KeyLatch::take(int key, bool repeat) {
    if (key < 0 || key >= kKeys) return 0;
    const size_t k = size_t(key);
    const int n = g_presses[k] + (repeat ? g_repeats[k] : 0);
    g_presses[k] = g_repeats[k] = 0;
    return n;
}

void KeyLatch::clear() {
    g_presses.fill(0);
    g_repeats.fill(0);
}

}  // namespace accelscope
