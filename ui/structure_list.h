#pragma once
// The built structures kept side by side, each named by its kind and serial ("BVH <builder> #2",
// "kd-tree SAH #3", "grid #4"), one of them active: the box overlay, the statistics and the tree
// view show the active one.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/accel/accel_build.h"
#include "core/bvh/build/gpu_pool_log.h"
#include "core/bvh/bvh.h"

namespace accelscope {

struct BuiltStructure {
    uint32_t serial = 0;      // unique in the list's lifetime, never reused; set by StructureList
    std::string name;         // "BVH binned-sah #2"; set by StructureList
    AccelBuildParams params;  // the kind and the settings it was built with
    Accel accel;              // the structure, shared read-only
    AccelStats summary;       // every kind's figures (docs/algorithms.md section 1 per kind)
    double seconds = 0.0;     // build wall time
    // gpu-sah: what its task pool did (the Statistics panel's timeline, the Boxes' "build phase").
    std::shared_ptr<const GpuPoolLog> gpu_pool;

    StructureKind kind() const { return params.kind; }
    SahCost cost() const { return cost_of(params); }
    bool empty() const { return accel.empty(); }
    const Bvh* bvh() const { return accel.get<Bvh>(); }
};

// "BVH binned-sah", "kd-tree SAH", "grid": what was or is being built, in names and messages.
std::string structure_title(const AccelBuildParams& p);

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
