#pragma once
// Scene loading at the boundary: errors are values naming the file and the problem; nothing a
// user can put in a file makes a loader crash.
#include <string>
#include <vector>

#include "assets/load_result.h"
#include "core/job.h"
#include "core/scene/scene.h"

namespace accelscope {

// SCENE spec as the CLI and GUI accept it: a file path (.gltf .glb .obj .ply .off .stl, by
// extension, case-insensitive), "procedural:NAME[:N]", or empty for the bundled default scene.
// Sets scene.name and scene.stats.load_seconds.
LoadResult load_scene(const std::string& spec, const JobControl& job = {});

// Supported file extensions (lower case, with the dot), for help texts and the file browser.
const std::vector<std::string>& supported_extensions();

}  // namespace accelscope
