#pragma once
// Reads the bound read framebuffer (an OffscreenTarget, or the window's back buffer before the
// swap) into an Image with y = 0 at the top, the camera's and PNG's convention (GL's rows go
// bottom-up).
#include "core/render/image.h"

namespace accelscope {

Image read_framebuffer(uint32_t width, uint32_t height);

}  // namespace accelscope
