#include "assets/load_error.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace accelscope {

bool read_whole_file(const std::filesystem::path& file, std::string& out, std::string& problem) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
        problem = "file not found";
        return false;
    }
    if (std::filesystem::is_directory(file, ec)) {
        problem = "is a directory, not a file";
        return false;
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        problem = std::string("cannot open for reading (") + std::strerror(errno) + ")";
        return false;
    }
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size < 0) {
        problem = "cannot determine the file size";
        return false;
    }
    out.resize(static_cast<size_t>(size));
    if (size > 0 && !in.read(out.data(), size)) {
        problem = "read error";
        return false;
    }
    return true;
}

std::string lower_extension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace accelscope
