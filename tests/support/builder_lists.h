#pragma once
// The builders the tests iterate, read from the builder table (core/bvh/build/builders.h), so a
// new row is checked by every test without an edit here.
#include <vector>

#include "core/bvh/build/builders.h"
#include "core/bvh/build/gpu_bvh_backend.h"

namespace accelscope::test {

// A GPU builder's row builds only where its backend is registered and a GL context can be made
// (render_tests and the program; not core_tests, which link no GL).
inline bool can_build_here(const BuilderRow& r) {
    return !r.gpu || gpu_builder_problem(r.id).empty();
}

// Builders that make a tree from the primitives alone (not the insertion builders).
inline std::vector<BvhBuilder> top_down_builders() {
    std::vector<BvhBuilder> v;
    for (const BuilderRow& r : bvh_builders())
        if (!r.insertion && can_build_here(r)) v.push_back(r.id);
    return v;
}

// Builders whose tree insertion-opt (BHH13) can start from.
inline std::vector<BvhBuilder> bhh13_seed_builders() {
    std::vector<BvhBuilder> v;
    for (const BuilderRow& r : bvh_builders())
        if (r.seeds_bhh13 && can_build_here(r)) v.push_back(r.id);
    return v;
}

}  // namespace accelscope::test
