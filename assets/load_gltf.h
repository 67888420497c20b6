#pragma once
// glTF 2.0 (.gltf with external or data-URI buffers, .glb) via tinygltf.
//
// The default scene's node hierarchy is flattened: every node with a mesh becomes one instance
// (world transform = product of the TRS / matrix transforms down the hierarchy), so a mesh used by
// k nodes contributes k instances. Mesh ids are glTF mesh indices. face_id is the index of the
// triangle within its glTF mesh, counted over the mesh's triangle-producing primitives in order
// (strips and fans count their n-2 triangles), so the same face has the same id in every instance.
#include <filesystem>

#include "assets/load_result.h"
#include "core/job.h"

namespace accelscope {

LoadResult load_gltf(const std::filesystem::path& file, const JobControl& job);

}  // namespace accelscope
