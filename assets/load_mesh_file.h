#pragma once
// OBJ, PLY (ASCII and binary), OFF and STL (ASCII and binary) via OpenMesh, into one mesh and one
// instance. Polygons are triangulated as fans over the face's vertices in file order;
// face_id is the index of the face as OpenMesh stores it (the file's face order; faces OpenMesh
// refuses are missing and reported as a warning).
#include <filesystem>
#include <string>

#include "assets/load_result.h"
#include "core/job.h"

namespace accelscope {

// `ext` is the lower-case extension (".obj", ".ply", ".off", ".stl").
LoadResult load_mesh_file(const std::filesystem::path& file, const std::string& ext,
                          const JobControl& job);

}  // namespace accelscope
