#pragma once
// Small ImGui widgets the parameter panels share: every field limited to the range core
// validate() accepts, so a panel never holds a value a build would refuse.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "ui/imgui_include.h"

namespace accelscope {

// An unsigned field edited as an int, clamped to [lo, hi] (InputInt itself does not clamp); the
// tooltip gives the help text and the range.
inline void input_uint(const char* label, uint32_t& value, uint32_t lo, uint32_t hi,
                       const char* help) {
    int v = int(value);
    if (ImGui::InputInt(label, &v)) value = uint32_t(std::clamp<int64_t>(v, lo, hi));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%u..%u)", help, lo, hi);
}

// The tooltip of the item drawn last, while it is hovered.
inline void tooltip(const char* text) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// A button with its tooltip; true when pressed.
inline bool button(const char* label, const char* tip) {
    const bool pressed = ImGui::Button(label);
    tooltip(tip);
    return pressed;
}

// A combo over an enum's options, each shown by name(option).
template <class T, size_t N, class Name>
void enum_combo(const char* label, T& value, const T (&options)[N], Name&& name) {
    if (ImGui::BeginCombo(label, name(value))) {
        for (T o : options)
            if (ImGui::Selectable(name(o), o == value)) value = o;
        ImGui::EndCombo();
    }
}

}  // namespace accelscope
