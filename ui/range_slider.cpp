#include "ui/range_slider.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/imgui_include.h"
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <imgui_internal.h>
#pragma GCC diagnostic pop

namespace accelscope {

int range_slider_pick(int lo, int hi, float at) {
    if (lo == hi) return at < float(lo) ? 0 : 1;
    return std::abs(at - float(lo)) <= std::abs(at - float(hi)) ? 0 : 1;
}

bool range_slider_int(const char* label, int& lo, int& hi, int min, int max,
                      RangeSliderTrack* track) {
    ImGuiWindow* window = ImGui::GetCurrentWindow();
    if (window->SkipItems) return false;
    if (max < min) max = min;
    const int old_lo = lo, old_hi = hi;
    lo = std::clamp(lo, min, max);
    hi = std::clamp(hi, lo, max);

    const ImGuiStyle& style = ImGui::GetStyle();
    const ImGuiID id = window->GetID(label);
    // The label is followed by the two values ("depth range  0..12"), sized for the widest ones.
    const int label_len = int(ImGui::FindRenderedTextEnd(label) - label);
    char text[160];
    const auto label_and_values = [&](int a, int b) {
        std::snprintf(text, sizeof text, "%.*s  %d..%d", label_len, label, a, b);
        return text;
    };
    const ImVec2 text_size = ImGui::CalcTextSize(label_and_values(min, max), nullptr, true);
    // The bar gives up the room the values take, so label and values stay where other widgets'
    // labels are.
    char values[48];
    std::snprintf(values, sizeof values, "%d..%d  ", min, max);
    const float width =
        std::max(ImGui::CalcItemWidth() - ImGui::CalcTextSize(values).x, 4.0f * style.GrabMinSize);
    const ImVec2 pos = window->DC.CursorPos;
    const ImRect frame(pos, ImVec2(pos.x + width, pos.y + text_size.y + 2 * style.FramePadding.y));
    const ImRect total(
        frame.Min,
        ImVec2(frame.Max.x + (text_size.x > 0 ? style.ItemInnerSpacing.x + text_size.x : 0),
               frame.Max.y));
    ImGui::ItemSize(total, style.FramePadding.y);
    if (!ImGui::ItemAdd(total, id, &frame)) return false;

    // Value <-> x: the handles' centres run from one grab half-width inside each end.
    const float grab_w = std::max(style.GrabMinSize, 8.0f);
    const float x0 = frame.Min.x + grab_w * 0.5f + 1.0f, x1 = frame.Max.x - grab_w * 0.5f - 1.0f;
    const int span = std::max(max - min, 1);
    auto x_of = [&](int v) { return x0 + (x1 - x0) * float(v - min) / float(span); };
    if (track) *track = RangeSliderTrack{x0, x1, 0.5f * (frame.Min.y + frame.Max.y)};
    auto value_at = [&](float x) {
        return float(min) + (x - x0) / std::max(x1 - x0, 1.0f) * float(span);
    };

    bool hovered = false, held = false;
    ImGui::ButtonBehavior(frame, id, &hovered, &held, ImGuiButtonFlags_PressedOnClick);
    ImGuiStorage* storage = ImGui::GetStateStorage();
    const ImGuiID handle_key = id + 1;  // which handle this press drags
    if (ImGui::IsItemActivated())
        storage->SetInt(handle_key, range_slider_pick(lo, hi, value_at(ImGui::GetIO().MousePos.x)));
    if (held) {
        const int v = std::clamp(int(std::lround(value_at(ImGui::GetIO().MousePos.x))), min, max);
        if (storage->GetInt(handle_key, 0) == 0)
            lo = std::min(v, hi);
        else
            hi = std::max(v, lo);
    }

    // Frame, the selected span, the two handles.
    ImDrawList* draw = window->DrawList;
    const ImU32 bg = ImGui::GetColorU32(held      ? ImGuiCol_FrameBgActive
                                        : hovered ? ImGuiCol_FrameBgHovered
                                                  : ImGuiCol_FrameBg);
    ImGui::RenderFrame(frame.Min, frame.Max, bg, true, style.FrameRounding);
    const float y0 = frame.Min.y + 2.0f, y1 = frame.Max.y - 2.0f;
    draw->AddRectFilled(ImVec2(x_of(lo), y0 + 3.0f), ImVec2(x_of(hi), y1 - 3.0f),
                        ImGui::GetColorU32(ImGuiCol_SliderGrab, 0.35f));
    const int active_handle = held ? storage->GetInt(handle_key, 0) : -1;
    for (int k = 0; k < 2; ++k) {
        const float cx = x_of(k == 0 ? lo : hi);
        draw->AddRectFilled(ImVec2(cx - grab_w * 0.5f, y0), ImVec2(cx + grab_w * 0.5f, y1),
                            ImGui::GetColorU32(active_handle == k ? ImGuiCol_SliderGrabActive
                                                                  : ImGuiCol_SliderGrab),
                            style.GrabRounding);
    }
    // The values go beside the bar, where no handle can cover them (text_size leaves room).
    ImGui::RenderText(
        ImVec2(frame.Max.x + style.ItemInnerSpacing.x, frame.Min.y + style.FramePadding.y),
        label_and_values(lo, hi));

    const bool changed = lo != old_lo || hi != old_hi;
    if (changed) ImGui::MarkItemEdited(id);
    return changed;
}

}  // namespace accelscope
