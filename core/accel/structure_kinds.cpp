// The table of structure kinds: a kind is its folder in core/ and its adapter, listed here.
#include "core/accel/structure_kinds.h"

#include <array>

#include "core/bvh/bvh_adapter.h"
#include "core/grid/grid_adapter.h"
#include "core/kdtree/kd_adapter.h"
#include "core/wide/wide_adapter.h"

namespace accelscope {

namespace {

// In enum order (kind_row indexes by value).
constexpr StructureKindRow kRows[] = {
    {StructureKind::Bvh, "bvh", "BVH", "nodes", "leaves", "SAH cost", true, true, bvh_adapter},
    {StructureKind::Kdtree, "kdtree", "kd-tree", "nodes", "leaves", "SAH cost", true, false,
     kd_adapter},
    {StructureKind::Grid, "grid", "uniform grid", "cells", "non-empty cells", "expected cost",
     false, false, grid_adapter},
    {StructureKind::Bvh4, "bvh4", "BVH4", "nodes", "leaves", "SAH cost", true, true, bvh4_adapter},
    {StructureKind::Bvh8, "bvh8", "BVH8", "nodes", "leaves", "SAH cost", true, true, bvh8_adapter},
};

constexpr bool in_enum_order() {
    for (size_t i = 0; i < std::size(kRows); ++i)
        if (size_t(kRows[i].id) != i) return false;
    return true;
}
static_assert(in_enum_order(), "structure kind rows must be in StructureKind order");

constexpr std::array<StructureKind, std::size(kRows)> kinds() {
    std::array<StructureKind, std::size(kRows)> k{};
    for (size_t i = 0; i < k.size(); ++i) k[i] = kRows[i].id;
    return k;
}
constexpr std::array<StructureKind, std::size(kRows)> kKinds = kinds();

}  // namespace

std::span<const StructureKindRow> structure_kind_rows() { return kRows; }

const StructureKindRow& kind_row(StructureKind k) {
    const size_t i = size_t(k);
    return i < std::size(kRows) ? kRows[i] : kRows[0];
}

const StructureAdapter& adapter_of(StructureKind k) { return kind_row(k).adapter(); }

std::span<const StructureKind> structure_kinds() { return kKinds; }

const char* structure_name(StructureKind k) { return kind_row(k).name; }

std::optional<StructureKind> parse_structure(std::string_view name) {
    for (const StructureKindRow& r : kRows)
        if (name == r.name) return r.id;
    return std::nullopt;
}

std::string structure_names() {
    std::string s;
    for (const StructureKindRow& r : kRows) {
        if (!s.empty()) s += ", ";
        s += r.name;
    }
    return s;
}

bool built_by_bvh_builder(StructureKind k) { return kind_row(k).bvh_builder; }

bool Accel::empty() const { return !data_ || adapter_of(kind_).empty(*this); }

}  // namespace accelscope
