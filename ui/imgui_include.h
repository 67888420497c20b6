#pragma once
// Dear ImGui 1.86 as packaged (the GLFW and OpenGL3 backends are inside libimgui.a). Its headers
// are third-party code: keep them out of the project's warning flags.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <imgui.h>
#include <imgui_stdlib.h>  // ImGui::InputText over a std::string (in libimgui.a too)
#pragma GCC diagnostic pop
