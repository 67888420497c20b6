#pragma once
// Small helpers shared by the loaders: every failure becomes "<file>: <problem>".
#include <filesystem>
#include <string>

#include "assets/load_result.h"

namespace accelscope {

inline LoadResult load_failure(const std::string& file, const std::string& problem) {
    LoadResult r;
    r.error = file + ": " + problem;
    return r;
}

// Reads a whole file into `out`; on failure returns false and sets `problem` ("cannot open ...").
bool read_whole_file(const std::filesystem::path& file, std::string& out, std::string& problem);

// Lower-case extension with the dot (".glb"), "" when there is none.
std::string lower_extension(const std::filesystem::path& file);

}  // namespace accelscope
