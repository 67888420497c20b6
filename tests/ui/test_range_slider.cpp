// The two-handled depth-range slider (ui/range_slider.h) driven through ImGui's input state in
// an EGL surfaceless context: a press moves the nearer handle, a drag follows the mouse, the
// handles never cross, and values outside the range are clamped. Skips without EGL surfaceless.
#include <algorithm>

#include "imgui_panel_test.h"
#include "render/gl.h"
#include "ui/imgui_include.h"
#include "ui/range_slider.h"

using namespace accelscope;

namespace {

class RangeSliderTest : public test::ImguiPanelTest<400, 120> {
  protected:
    // One frame with the mouse at x (slider row) and the left button as given; returns whether
    // the slider reported a change. The handles' track is recorded for the next positions.
    bool frame(float x, bool down) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = ImVec2(x, row_y_);
        io.MouseDown[0] = down;
        imgui_->begin_frame(kW, kH, 1.0f / 60.0f);
        ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(float(kW), float(kH)), ImGuiCond_Always);
        ImGui::Begin("slider test", nullptr, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove);
        ImGui::SetNextItemWidth(300.0f);
        const bool changed = range_slider_int("depth", lo_, hi_, 0, 20, &track_);
        ImGui::End();
        imgui_->end_frame();
        row_y_ = track_.y;
        return changed;
    }
    // Mouse x of value v on the handles' track.
    float x_of(int v) const {
        return track_.x_min + (track_.x_max - track_.x_min) * float(v) / 20.0f;
    }

    int lo_ = 2, hi_ = 10;
    RangeSliderTrack track_;
    float row_y_ = 0;
};

TEST(RangeSliderPick, NearerHandle) {
    EXPECT_EQ(range_slider_pick(2, 10, 3.0f), 0);
    EXPECT_EQ(range_slider_pick(2, 10, 9.0f), 1);
    EXPECT_EQ(range_slider_pick(2, 10, 6.0f), 0);  // equidistant: the lower handle
    EXPECT_EQ(range_slider_pick(5, 5, 4.0f), 0);   // handles together: by side
    EXPECT_EQ(range_slider_pick(5, 5, 6.0f), 1);
}

TEST_F(RangeSliderTest, DragMovesTheNearerHandleWithoutCrossing) {
    frame(-100.0f, false);  // lays the window out; the mouse is outside
    frame(-100.0f, false);
    EXPECT_EQ(lo_, 2);
    EXPECT_EQ(hi_, 10);
    // Press near the upper handle and drag it to 15.
    EXPECT_FALSE(frame(x_of(9), false));
    EXPECT_TRUE(frame(x_of(9), true));  // the press itself moves it to the mouse
    EXPECT_EQ(hi_, 9);
    frame(x_of(15), true);
    EXPECT_EQ(lo_, 2);
    EXPECT_EQ(hi_, 15);
    frame(x_of(15), false);
    // Press near the lower handle and drag past the upper one: it stops there.
    frame(x_of(3), true);
    EXPECT_EQ(lo_, 3);
    frame(x_of(19), true);
    EXPECT_EQ(lo_, 15);
    EXPECT_EQ(hi_, 15);
    frame(x_of(19), false);
    // Handles together: a press right of them takes the upper one.
    frame(x_of(18), true);
    frame(x_of(20) + 50.0f, true);  // beyond the end: clamped to max
    EXPECT_EQ(lo_, 15);
    EXPECT_EQ(hi_, 20);
    frame(0.0f, false);
    EXPECT_EQ(debug().errors(), 0u);
}

TEST_F(RangeSliderTest, OutOfRangeValuesAreClamped) {
    lo_ = -4;
    hi_ = 99;
    frame(-100.0f, false);
    EXPECT_EQ(lo_, 0);
    EXPECT_EQ(hi_, 20);
    lo_ = 12;
    hi_ = 7;  // crossed: hi raised to lo
    frame(-100.0f, false);
    EXPECT_EQ(lo_, 12);
    EXPECT_EQ(hi_, 12);
}

}  // namespace
