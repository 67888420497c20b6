#pragma once
// LBVH (Karras 2012, "Maximizing parallelism in the construction of BVHs, octrees and k-d trees";
// docs/algorithms.md section 4): box centres as 30-bit Morton codes in the centroid box, sorted;
// the binary radix tree over the sorted keys, each inner node found on its own (paper section 4);
// subtrees of at most max-leaf primitives collapsed into leaves; boxes bottom-up.
#include <cstdint>
#include <span>
#include <vector>

#include "core/bvh/build/build_prims.h"
#include "core/bvh/build/top_down_config.h"
#include "core/bvh/bvh.h"
#include "core/exec/executor.h"
#include "core/job.h"

namespace accelscope {

// The sorted keys: Morton code << 32 | primitive id (unique, so ties go by id).
std::vector<uint64_t> lbvh_keys(const BuildPrims& prims, const Executor& exec);

// The radix tree of n sorted unique keys: inner node i (0..n-2; 0 is the root) covers the keys
// [first[i], last[i]]; a child is an inner node, or key k as k | kLeaf.
struct RadixTree {
    static constexpr uint32_t kLeaf = 0x80000000u;
    std::vector<uint32_t> first, last, left, right;
    std::vector<uint8_t> split_bit;  // the highest bit in which the node's keys differ (63..0)
};
RadixTree build_radix_tree(std::span<const uint64_t> keys, const Executor& exec);

// Reads max_leaf and max_depth (a node at max_depth becomes a leaf, as in the top-down builders).
Bvh build_lbvh(const BuildPrims& prims, const TopDownConfig& config,
               const Executor& exec = Executor::parallel(), const JobControl& job = {});
// The same from sorted unique keys made elsewhere (the GPU LBVH's codes: its tree must equal
// this one node for node, render/gpu_lbvh.h).
Bvh build_lbvh_from_keys(const BuildPrims& prims, std::span<const uint64_t> keys,
                         const TopDownConfig& config, const Executor& exec = Executor::parallel(),
                         const JobControl& job = {});

}  // namespace accelscope
