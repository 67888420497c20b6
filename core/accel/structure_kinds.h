#pragma once
// The structure kinds, one row each (docs/architecture.md "Registries"): the CLI's --structure,
// the Structure panel, the reports and the tests iterate the rows; the row's adapter does the
// rest.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/accel/structure_adapter.h"
#include "core/accel/structure_kind.h"

namespace accelscope {

struct StructureKindRow {
    StructureKind id;
    const char* name;       // CLI and JSON: "bvh"
    const char* title;      // menus: "BVH", "kd-tree", "uniform grid"
    const char* node_word;  // "nodes", "cells": what AccelStats::nodes counts
    const char* leaf_word;  // "leaves", "non-empty cells": what AccelStats::leaves counts
    const char* cost_word;  // "SAH cost", "expected cost": what AccelStats::cost is
    bool has_depth;         // a hierarchy (AccelStats::depth_max means something)
    // Built by a BVH builder (the builder table's): its settings are the BVH's parameters, which
    // the CLI and the panel list once, under the BVH.
    bool bvh_builder;
    const StructureAdapter& (*adapter)();
};

std::span<const StructureKindRow> structure_kind_rows();
const StructureKindRow& kind_row(StructureKind k);
const StructureAdapter& adapter_of(StructureKind k);

std::span<const StructureKind> structure_kinds();
const char* structure_name(StructureKind k);  // "bvh", "kdtree", "grid"
std::optional<StructureKind> parse_structure(std::string_view name);
std::string structure_names();  // comma-separated
bool built_by_bvh_builder(StructureKind k);

}  // namespace accelscope
