#include "ui/structure_list.h"

#include <algorithm>

namespace accelscope {

AccelBuildParams BuiltStructure::build_params() const {
    return AccelBuildParams{kind, params, kd_params, grid_params};
}

bool BuiltStructure::empty() const {
    switch (kind) {
        case StructureKind::Bvh:
            return bvh.empty();
        case StructureKind::Kdtree:
            return !kd || kd->empty();
        case StructureKind::Grid:
            return !grid || grid->empty();
    }
    return true;
}

std::string structure_title(const AccelBuildParams& p) {
    switch (p.kind) {
        case StructureKind::Bvh:
            return std::string("BVH ") + builder_name(p.bvh.builder);
        case StructureKind::Kdtree:
            return "kd-tree SAH";
        case StructureKind::Grid:
            return "grid";
    }
    return "?";
}

void StructureList::name(BuiltStructure& s) {
    s.serial = next_serial_++;
    s.name = structure_title(s.build_params()) + " #" + std::to_string(s.serial);
    if (s.kind == StructureKind::Bvh && !s.summary.bvh) s.summary = accel_stats_of(s.stats);
}

const BuiltStructure& StructureList::add(BuiltStructure s) {
    name(s);
    items_.push_back(std::move(s));
    active_ = items_.size() - 1;
    return items_.back();
}

const BuiltStructure& StructureList::replace_active(BuiltStructure s) {
    if (items_.empty()) return add(std::move(s));
    name(s);
    items_[active_] = std::move(s);
    return items_[active_];
}

const BuiltStructure& StructureList::replace(uint32_t serial, BuiltStructure s) {
    const auto it = std::find_if(items_.begin(), items_.end(),
                                 [serial](const BuiltStructure& b) { return b.serial == serial; });
    if (it == items_.end()) return add(std::move(s));
    active_ = size_t(it - items_.begin());
    return replace_active(std::move(s));
}

void StructureList::remove(size_t index) {
    if (index >= items_.size()) return;
    items_.erase(items_.begin() + std::ptrdiff_t(index));
    if (index < active_) --active_;
    active_ = items_.empty() ? 0 : std::min(active_, items_.size() - 1);
}

void StructureList::set_active(size_t index) {
    if (index < items_.size()) active_ = index;
}

}  // namespace accelscope
