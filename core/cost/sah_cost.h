#pragma once
// The SAH constants every structure's cost model shares (docs/algorithms.md section 1): K_T, the
// cost of one traversal step, and K_I, the cost of one ray/primitive test.
namespace accelscope {

struct SahCost {
    float kt = 1.0f;
    float ki = 1.0f;
};

}  // namespace accelscope
