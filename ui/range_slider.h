#pragma once
// A slider with two handles over one integer range (ImGui 1.86 has none): the depth range of the
// Boxes panel. A click or drag moves the nearer handle (the lower one when both are at the same
// place and the click is left of them); the handles cannot cross, so lo <= hi always.
namespace accelscope {

// Where the handles run: the screen x of value min and of value max (their centres).
struct RangeSliderTrack {
    float x_min = 0.0f, x_max = 0.0f, y = 0.0f;
};

// Edits [lo, hi] within [min, max]; returns true when either value changed. Values outside the
// range are clamped into it first. `track` (optional) receives the handles' track, for the tests.
bool range_slider_int(const char* label, int& lo, int& hi, int min, int max,
                      RangeSliderTrack* track = nullptr);

// The handle a press at slider position `at` (in value units) picks: 0 = lo, 1 = hi. Exposed for
// the tests.
int range_slider_pick(int lo, int hi, float at);

}  // namespace accelscope
