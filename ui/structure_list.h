#pragma once
// The built structures kept side by side, each named "BVH <builder> #<serial>", one of them
// active: the box overlay, the statistics and the tree view show the active one.
#include "core/bvh/build_params.h"
#include "core/bvh/bvh.h"
#include "core/bvh/bvh_stats.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace accelscope {

struct BuiltStructure {
    uint32_t serial = 0;  // unique in the list's lifetime, never reused; set by StructureList
    std::string name;     // "BVH binned-sah #2"; set by StructureList
    BvhBuildParams params;
    Bvh bvh;
    BvhStats stats;
    double seconds = 0.0;  // build wall time
};

class StructureList {
  public:
    // Names the structure, appends it and makes it active; returns it.
    const BuiltStructure& add(BuiltStructure s);
    // Puts s (newly named) in the active one's place; adds it when the list is empty.
    const BuiltStructure& replace_active(BuiltStructure s);
    // Puts s (newly named) in the place of the structure with this serial, and makes it active;
    // adds it when that one is gone (deleted meanwhile).
    const BuiltStructure& replace(uint32_t serial, BuiltStructure s);
    // Removes the structure at index; the active one stays active, or its neighbour takes over.
    void remove(size_t index);
    void set_active(size_t index);

    const BuiltStructure* active() const { return items_.empty() ? nullptr : &items_[active_]; }
    size_t active_index() const { return active_; }
    uint32_t active_serial() const { return items_.empty() ? 0 : items_[active_].serial; }
    const std::vector<BuiltStructure>& items() const { return items_; }
    size_t size() const { return items_.size(); }
    bool empty() const { return items_.empty(); }

  private:
    void name(BuiltStructure& s);

    std::vector<BuiltStructure> items_;
    size_t active_ = 0;
    uint32_t next_serial_ = 1;
};

}  // namespace accelscope
