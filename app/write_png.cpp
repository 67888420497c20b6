#include "app/write_png.h"

// libstb ships the implementation compiled in: no STB_IMAGE_WRITE_IMPLEMENTATION here.
#include <stb_image_write.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>

namespace accelscope {

std::string write_png(const std::string& path, const Image& image) {
    if (image.empty() || image.pixels.size() != size_t(image.width) * image.height)
        return path + ": no image to write (" + std::to_string(image.width) + " x " +
               std::to_string(image.height) + ")";
    if (image.width > uint32_t(std::numeric_limits<int>::max() / 4))
        return path + ": image too wide for PNG output (" + std::to_string(image.width) + " px)";
    // stb only reports success or failure; check the usual causes first for a useful message.
    const std::filesystem::path p(path);
    std::error_code ec;
    if (p.has_parent_path() && !std::filesystem::is_directory(p.parent_path(), ec))
        return path + ": directory " + p.parent_path().string() + " does not exist";
    if (std::filesystem::is_directory(p, ec)) return path + ": is a directory";
    errno = 0;
    const int ok = stbi_write_png(path.c_str(), int(image.width), int(image.height), 4,
                                  image.data(), int(image.width * 4));
    if (!ok) {
        const int err = errno;
        return path + ": cannot write PNG" +
               (err ? std::string(" (") + std::strerror(err) + ")" : "");
    }
    return {};
}

}  // namespace accelscope
