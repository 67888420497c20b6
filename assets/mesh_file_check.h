#pragma once
// Checks OpenMesh does not make. OpenMesh's readers silently drop faces whose vertex indices are
// out of range, "succeed" on garbage with zero faces, and read a wrongly sized binary STL as
// ASCII. A light scan of the file text finds these and names the problem instead.
#include <cstdint>
#include <string>
#include <string_view>

namespace accelscope {

struct MeshFileCheck {
    std::string problem;          // "" when the file looks fine
    int64_t declared_faces = -1;  // faces the file declares or contains (-1: not known)
    // When set, read this instead of the file: the same mesh in a form OpenMesh parses correctly
    // (OFF with comments or without the edge count).
    std::string canonical_text;
};

// `ext` is the lower-case extension (".obj", ".off", ".ply", ".stl"); `text` the whole file.
// OBJ: every face index (1-based, negative = relative) must name an existing vertex.
// OFF (ASCII): header counts, face indices < vertex count, no missing lines; canonical_text.
// PLY: header parsed; for ASCII, face indices < vertex count and no missing lines.
// STL: binary size must be 84 + 50 * count unless the file is ASCII ("solid ...").
MeshFileCheck check_mesh_file(const std::string& ext, std::string_view text);

}  // namespace accelscope
