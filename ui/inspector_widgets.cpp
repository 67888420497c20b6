#include "ui/inspector_widgets.h"

#include <cstdio>

#include "ui/imgui_include.h"

namespace accelscope {

void inspector_link(ExplorerState& state, const char* label, uint32_t node, size_t nodes) {
    const bool valid = node < nodes;
    ImGui::BeginDisabled(!valid);
    char text[64];
    if (valid)
        std::snprintf(text, sizeof text, "%s %u", label, node);
    else
        std::snprintf(text, sizeof text, "%s -", label);
    if (ImGui::SmallButton(text) && valid) {
        state.selected_node = node;
        state.reveal_selected = true;
    }
    ImGui::EndDisabled();
}

void hex_dump(const void* p, size_t size, size_t offset) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t line = 0; line < size; line += 16) {
        char text[128];
        int len = std::snprintf(text, sizeof text, "%08zx ", offset + line);
        for (size_t i = line; i < size && i < line + 16; ++i)
            len += std::snprintf(text + len, sizeof text - size_t(len), "%s%02x",
                                 (i % 4 == 0) ? " " : "", b[i]);
        ImGui::TextUnformatted(text);
    }
}

void prim_list(uint32_t count, const std::vector<uint32_t>& ids) {
    ImGui::Text("%u primitives:", count);
    for (const uint32_t id : ids) {
        ImGui::SameLine();
        ImGui::Text("%u", id);
    }
    if (count > ids.size()) {
        ImGui::SameLine();
        ImGui::Text("... and %u more", count - uint32_t(ids.size()));
    }
}

}  // namespace accelscope
