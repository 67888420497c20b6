#pragma once
// The stepper's ray-plane diagram (issue 19; ui/ray_diagram.h) from what its 3D overlay draws: the
// same boxes in the same colours cut by the plane through the ray, the ray, the interval still
// searched, the current node's entry and exit distances, the closest hit, and the state lines
// (the node, the stack or the HDW11 state, and the second traversal's).
#include <vector>

#include "render/box_batch.h"
#include "ui/stepper_state.h"

namespace accelscope {

// `boxes`: the overlay's boxes (a flat one: the kd split plane); `t_end`: where the ray is drawn
// to (its hit, or where it leaves the scene).
RayDiagram make_ray_diagram(const StepperState& s, const std::vector<BoxInstance>& boxes,
                            float t_end, float scene_far);

}  // namespace accelscope
