#pragma once
// Predict mode's state (issue 19; core/stepper/predict.h), one per stepper and replay: the
// question asked at the current decision, the student's choice and the score.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/stepper/predict.h"

namespace accelscope {

struct PredictState {
    bool on = false;
    std::optional<PredictQuestion> question;  // asked with the events before it applied
    int chosen = -1;                          // the choice made (-1: none yet)
    uint32_t asked = 0, right = 0;
    bool finished = false;  // no decision is left after the position
};

// The predict section of a panel: asks the next decision from `position` on (moving the position
// to just before it), takes the student's choice, then shows the right answer and `explain` of
// the deciding event with it applied; Continue asks the next one. Returns the position to show.
size_t draw_predict(PredictState& p, size_t position,
                    const std::function<std::optional<PredictQuestion>(size_t)>& next,
                    const std::function<std::string(size_t)>& explain);

}  // namespace accelscope
