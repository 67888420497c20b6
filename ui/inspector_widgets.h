#pragma once
// Widgets the node inspector's sections share: a clickable link to a relative, a hex dump of a
// node's bytes, and a line of primitive ids.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ui/explorer_state.h"

namespace accelscope {

constexpr uint32_t kShownPrims = 8;  // primitive ids listed before "... and k more"

// A relative's link; `label` = "parent" etc. Disabled when the node is not below `nodes`.
void inspector_link(ExplorerState& state, const char* label, uint32_t node, size_t nodes);

// `size` bytes at `p` in hex, offset first; 16 per line.
void hex_dump(const void* p, size_t size, size_t offset);

// "<count> primitives: a b c ... and k more" (`ids`: the first few of them).
void prim_list(uint32_t count, const std::vector<uint32_t>& ids);

}  // namespace accelscope
