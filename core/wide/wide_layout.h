#pragma once
// The wide BVH's memory layout (docs/algorithms.md section 7, "Wide BVH"): plain data only, no
// member functions, so the per-ISA kernel files (core/wide/simd/) can include it without
// emitting inline code compiled for their instruction set.
#include <cstdint>

namespace accelscope {

// A child reference: kWideEmpty for an unused lane; an inner child's node index; or a leaf:
// kWideLeafBit | (blocks - 1) << kWideCountShift | first block.
inline constexpr uint32_t kWideEmpty = 0xffffffffu;
inline constexpr uint32_t kWideLeafBit = 0x80000000u;
inline constexpr uint32_t kWideCountShift = 25;
inline constexpr uint32_t kWideMaxBlocks = 64;                           // 6 bits of block count
inline constexpr uint32_t kWideFirstMask = (1u << kWideCountShift) - 1;  // 32M blocks

// An inner node of W children: the child boxes as SoA lanes (bmin[axis][lane], ...), so one
// SIMD slab test covers every child, and the W child references. Unused lanes hold the empty
// box (+inf, -inf), which every ray misses. 4 wide: 128 bytes; 8 wide: 256 bytes.
template <int W>
struct alignas(64) WideNode {
    float bmin[3][W];
    float bmax[3][W];
    uint32_t child[W];
    uint32_t pad[W];  // pad[0]: the mask of used lanes; the rest keeps whole cache lines
};
static_assert(sizeof(WideNode<4>) == 128 && sizeof(WideNode<8>) == 256);

// W triangles as SoA (v[vertex][axis][lane]) and their scene ids; unused lanes have id
// kWideEmpty and zero vertices. The vertices are kept (not v0 and two edges) so the SIMD test
// does the scalar watertight test's arithmetic exactly and finds the same t.
template <int W>
struct alignas(32) TriBlock {
    float v[3][3][W];
    uint32_t prim[W];
};
static_assert(sizeof(TriBlock<4>) == 160 && sizeof(TriBlock<8>) == 320);

}  // namespace accelscope
