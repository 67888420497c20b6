#pragma once
// Bounds-checked reading of glTF accessors. tinygltf parses the JSON and the buffers but does not
// check that an accessor's elements lie inside its bufferView and buffer, so every read here is
// validated first: a malformed file yields a message, never an out-of-bounds read.
#include <glm/vec3.hpp>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop

#include <cstdint>
#include <string>
#include <vector>

namespace accelscope {

// POSITION data: FLOAT VEC3 only (quantized positions of KHR_mesh_quantization are refused with a
// clear message). Sparse accessors are applied. Returns "" or the problem.
std::string read_gltf_positions(const tinygltf::Model& model, int accessor,
                                std::vector<glm::vec3>& out);

// Index data: SCALAR of UNSIGNED_BYTE / UNSIGNED_SHORT / UNSIGNED_INT, honouring byteStride and
// sparse substitution. Returns "" or the problem. Range against the vertex count is the caller's.
std::string read_gltf_indices(const tinygltf::Model& model, int accessor,
                              std::vector<uint32_t>& out);

}  // namespace accelscope
