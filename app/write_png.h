#pragma once
// PNG output of rendered images (stb_image_write), at the boundary where errors become messages.
#include <string>

#include "core/render/image.h"

namespace accelscope {

// Writes the image as an 8-bit RGBA PNG. Returns an empty string on success, otherwise
// "<path>: <problem>".
std::string write_png(const std::string& path, const Image& image);

}  // namespace accelscope
