#pragma once
// The structure kinds (rows of core/accel/structure_kinds.h), and the trait that names the kind
// of a structure type; each kind's header specialises it for its structure.
#include <cstdint>

namespace accelscope {

enum class StructureKind : uint8_t { Bvh, Kdtree, Grid, Bvh4, Bvh8 };

template <class Structure>
struct StructureTraits;  // static constexpr StructureKind kind = ...;

}  // namespace accelscope
