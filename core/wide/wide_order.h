#pragma once
// The order in which a wide node's hit children are visited, shared by the reference traversal
// and the SIMD kernels so both visit (and count) the same nodes: ascending keys
// (bits of t_entry with the low lane bits cleared) | lane, as Embree sorts its BVH4/8 children.
// Plain code in an unnamed namespace: the per-ISA kernel files include it, and each must keep its
// own copy (an inline function shared between files compiled for different ISAs is one symbol the
// linker may take from the AVX-512 file).
#include <cstdint>
#include <cstring>

namespace accelscope::wide_order {
namespace {

inline uint32_t key(float t_entry, uint32_t lane, uint32_t lane_mask) {
    uint32_t bits;
    std::memcpy(&bits, &t_entry, sizeof bits);
    return (bits & ~lane_mask) | lane;
}

// Sorts n keys ascending (n <= 8: insertion sort is what a sorting network of that size costs).
inline void sort(uint32_t* keys, int n) {
    for (int i = 1; i < n; ++i) {
        const uint32_t k = keys[i];
        int j = i - 1;
        while (j >= 0 && keys[j] > k) {
            keys[j + 1] = keys[j];
            --j;
        }
        keys[j + 1] = k;
    }
}

// The stack holds at most W - 1 entries per level: collapse keeps the depth within the binary
// tree's limit (128) plus the levels a huge leaf is chunked into (a 2^20-triangle leaf, the
// --max-leaf limit, takes 6 at W = 4: 2^20 / (64 blocks * 4) = 4^6).
template <int W>
inline constexpr int kStackSize = (W - 1) * (128 + 8) + 1;

}  // namespace
}  // namespace accelscope::wide_order
