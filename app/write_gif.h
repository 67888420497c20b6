#pragma once
// Animated GIF output (giflib) of exported step ranges (issue 19): each frame quantised to its own
// 256-colour map (giflib's median cut), shown for `delay_cs` hundredths of a second, looping.
#include <string>
#include <vector>

#include "core/render/image.h"

namespace accelscope {

// Every frame must have the first frame's size. Returns "" on success, otherwise "<path>:
// <problem>"; written to a part file and renamed, as write_png does.
std::string write_gif(const std::string& path, const std::vector<Image>& frames, int delay_cs);

}  // namespace accelscope
