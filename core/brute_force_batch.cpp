// brute_force_closest_batch: brute_force_closest for many rays, with the watertight test run on
// 8 (AVX2) or 4 (SSE2) triangles at once.
//
// Bit-identical results by construction, not by re-deriving the arithmetic. The SIMD kernel is
// only a filter: it repeats, lane by lane, exactly the float operations of intersect_triangle
// (core/geometry/triangle.h) up to its widened early rejection, and keeps every lane that could
// still be accepted. Each kept lane is then decided by the scalar intersect_triangle itself, with
// the ray's current closest t, in increasing triangle order: the very calls brute_force_closest
// makes for those triangles. A filtered-out triangle is one the scalar test would have rejected
// too, so the per-ray sequence of accepted hits, and the final Hit, are those of
// brute_force_closest.
//
// Why the filter never drops a triangle the scalar test accepts:
//  * The vector code performs the same IEEE operations, in the same order, on the same operands
//    (a - o, then ax - sx * az, ...), so every lane holds bit for bit the scalar u, v, w, det and
//    t_scaled. There must be no contraction into FMA: the AVX2 kernel is built for target
//    "avx2" only (FMA is a separate ISA flag, not implied), the SSE2 one for the x86-64 baseline.
//    Note that GCC does contract in C++ even with -std=c++20 once FMA is enabled (-march=native
//    ...), which would make the scalar reference itself disagree with this kernel; the tests in
//    tests/core/test_brute_force_batch.cpp would catch that.
//  * A lane where u, v or w is exactly 0 is where the scalar test switches to double precision;
//    the kernel does not follow that path, it keeps the lane for the scalar test unconditionally.
//  * The kernel compares against the closest t at the start of a group of lanes, which is >= the
//    t the scalar test would see for each of those triangles (it only decreases), and passing
//    t_scaled <= tmax * det * (1 + 1e-6f) is monotone in tmax for det > 0. (The one exception,
//    det = +inf with tmax = 0 giving NaN, needs t_scaled = -inf, where the scalar t is NaN and
//    rejected anyway.) The final test on the rounded t is left to the scalar code.
//  * Padding lanes hold NaN vertices: NaN reaches t_scaled and fails the early rejection, and
//    the scalar pass also skips ids past the end.
#include "core/brute_force_batch.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

namespace accelscope {

namespace {

constexpr int kBlockLanes = 8;

// Triangles transposed once per call: c[3 * vertex + axis][lane], 8 triangles per block, so a
// ray loads the axes its shear permutation (kx, ky, kz) picks as contiguous vectors.
struct alignas(32) TriBlock {
    float c[9][kBlockLanes];
};

std::vector<TriBlock> transpose(const Scene& scene) {
    const size_t n = scene.size();
    std::vector<TriBlock> blocks((n + kBlockLanes - 1) / kBlockLanes);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (!blocks.empty())
        for (auto& row : blocks.back().c) std::fill(std::begin(row), std::end(row), nan);
    for (size_t i = 0; i < n; ++i) {
        const Triangle& t = scene.triangles[i];
        TriBlock& b = blocks[i / kBlockLanes];
        const size_t lane = i % kBlockLanes;
        for (int a = 0; a < 3; ++a) {
            b.c[a][lane] = t.v0[a];
            b.c[3 + a][lane] = t.v1[a];
            b.c[6 + a][lane] = t.v2[a];
        }
    }
    return blocks;
}

typedef float F4 __attribute__((vector_size(16)));
typedef int32_t I4 __attribute__((vector_size(16)));
typedef float F8 __attribute__((vector_size(32)));
typedef int32_t I8 __attribute__((vector_size(32)));

// The movemask builtins are expanded inside the target("avx2") / baseline functions these get
// inlined into, so they need no target attribute of their own (which would forbid inlining them
// into the generic kernel). Arguments by reference: no 32-byte vector is passed by value.
[[gnu::always_inline]] inline int movemask(const I4& m) {
    return __builtin_ia32_movmskps(__builtin_bit_cast(F4, m));
}
[[gnu::always_inline]] inline int movemask(const I8& m) {
    return __builtin_ia32_movmskps256(__builtin_bit_cast(F8, m));
}

// out = (the vector at p) - o. Written through a reference rather than returned: returning a
// 32-byte vector from a function not built for AVX trips -Wpsabi (an error here), inlined or not.
template <class V>
[[gnu::always_inline]] inline void load_minus(V& out, const float* p, const V& o) {
    std::memcpy(&out, p, sizeof(V));  // memcpy: no aliasing questions; the blocks are aligned
    out -= o;
}

struct Context {
    const Scene& scene;
    const std::vector<Ray>& rays;
    std::vector<Hit>& hits;
    const std::vector<TriBlock>& blocks;
};

constexpr size_t kRayBlock = 32;
// 128 blocks = 1024 triangles = 36 KiB: the chunk stays in L1/L2 while the 32 rays of a ray block
// sweep it.
constexpr size_t kChunkBlocks = 128;

// One ray against blocks [b0, b1) with vectors of F (4 or 8 lanes; I: the matching mask type).
template <class F, class I>
[[gnu::always_inline]] inline void trace_chunk(const Context& ctx, const WatertightRay& wr,
                                               float tmin, size_t b0, size_t b1, Hit& best) {
    constexpr int L = int(sizeof(F) / sizeof(float));
    const Triangle* tris = ctx.scene.triangles.data();
    const size_t n = ctx.scene.size();
    const int kx = wr.kx, ky = wr.ky, kz = wr.kz;
    const F ox = F{} + wr.origin[kx], oy = F{} + wr.origin[ky], oz = F{} + wr.origin[kz];
    const F sx = F{} + wr.sx, sy = F{} + wr.sy, sz = F{} + wr.sz;
    const F vtmin = F{} + tmin;
    for (size_t b = b0; b < b1; ++b) {
        const TriBlock& blk = ctx.blocks[b];
        for (int off = 0; off < kBlockLanes; off += L) {
            // intersect_triangle, operation for operation (see the file comment).
            F akx, aky, akz, bkx, bky, bkz, ckx, cky, ckz;
            load_minus(akx, &blk.c[kx][off], ox);
            load_minus(aky, &blk.c[ky][off], oy);
            load_minus(akz, &blk.c[kz][off], oz);
            load_minus(bkx, &blk.c[3 + kx][off], ox);
            load_minus(bky, &blk.c[3 + ky][off], oy);
            load_minus(bkz, &blk.c[3 + kz][off], oz);
            load_minus(ckx, &blk.c[6 + kx][off], ox);
            load_minus(cky, &blk.c[6 + ky][off], oy);
            load_minus(ckz, &blk.c[6 + kz][off], oz);
            const F ax = akx - sx * akz, ay = aky - sy * akz;
            const F bx = bkx - sx * bkz, by = bky - sy * bkz;
            const F cx = ckx - sx * ckz, cy = cky - sy * ckz;
            const F u = cx * by - cy * bx;
            const F v = ax * cy - ay * cx;
            const F w = bx * ay - by * ax;
            // Exact zeros take the scalar double-precision path: always keep those lanes.
            const I zero = (u == 0.0f) | (v == 0.0f) | (w == 0.0f);
            const I mixed =
                ((u < 0.0f) | (v < 0.0f) | (w < 0.0f)) & ((u > 0.0f) | (v > 0.0f) | (w > 0.0f));
            // Most rays miss most triangles: stop here when every lane is out on the signs alone.
            if (movemask(zero | ~mixed) == 0) continue;
            F det = u + v + w;
            const F az = sz * akz, bz = sz * bkz, cz = sz * ckz;
            F t_scaled = u * az + v * bz + w * cz;
            // The two-sided flip, done as a sign-bit xor: the same as negating both where
            // det < 0; it differs only for det = -0 (rejected below either way) and NaN (no
            // comparison passes either way).
            const I sign = __builtin_bit_cast(I, det) & (I{} + INT32_MIN);
            det = __builtin_bit_cast(F, __builtin_bit_cast(I, det) ^ sign);
            t_scaled = __builtin_bit_cast(F, __builtin_bit_cast(I, t_scaled) ^ sign);
            const F vtmax = F{} + best.t;  // >= the tmax the scalar test sees for these lanes
            const I in_range = (det != 0.0f) & (t_scaled >= vtmin * det * (1.0f - 1e-6f) - 1e-30f) &
                               (t_scaled <= vtmax * det * (1.0f + 1e-6f));
            unsigned bits = unsigned(movemask(zero | (~mixed & in_range)));
            while (bits) {
                const size_t i = b * kBlockLanes + size_t(off) + size_t(__builtin_ctz(bits));
                bits &= bits - 1;
                if (i >= n) break;  // padding (NaN lanes, never kept; belt and braces)
                TriangleHit th;
                if (intersect_triangle(wr, tris[i], tmin, best.t, th) &&
                    closer(th.t, uint32_t(i), best))
                    best = Hit{th.t, th.u, th.v, uint32_t(i)};
            }
        }
    }
}

// Rays [r0, r1) against all triangles, chunk by chunk; per ray the triangles are still visited in
// increasing order, as brute_force_closest visits them.
template <class F, class I>
[[gnu::always_inline]] inline void trace_ray_block(const Context& ctx, size_t r0, size_t r1) {
    std::vector<WatertightRay> wr;
    wr.reserve(r1 - r0);
    for (size_t r = r0; r < r1; ++r) {
        wr.emplace_back(ctx.rays[r]);
        // What brute_force_closest does to a fresh Hit (a NaN tmax leaves t = inf).
        Hit& h = ctx.hits[r];
        h = Hit{};
        if (ctx.rays[r].tmax < h.t) h.t = ctx.rays[r].tmax;
    }
    for (size_t b0 = 0; b0 < ctx.blocks.size(); b0 += kChunkBlocks) {
        const size_t b1 = std::min(ctx.blocks.size(), b0 + kChunkBlocks);
        for (size_t r = r0; r < r1; ++r)
            trace_chunk<F, I>(ctx, wr[r - r0], ctx.rays[r].tmin, b0, b1, ctx.hits[r]);
    }
    for (size_t r = r0; r < r1; ++r)
        if (!ctx.hits[r].valid()) ctx.hits[r] = Hit{};
}

// The two instantiations, each compiled for its own ISA. Only "avx2": no FMA (see the top).
__attribute__((target("avx2"))) void trace_ray_block_avx2(const Context& ctx, size_t r0,
                                                          size_t r1) {
    trace_ray_block<F8, I8>(ctx, r0, r1);
}
void trace_ray_block_sse2(const Context& ctx, size_t r0, size_t r1) {
    trace_ray_block<F4, I4>(ctx, r0, r1);
}

}  // namespace

namespace detail {

bool brute_force_has_avx2() {
    static const bool has = __builtin_cpu_supports("avx2");
    return has;
}

void brute_force_closest_batch(const Scene& scene, const std::vector<Ray>& rays,
                               std::vector<Hit>& hits, BruteForceIsa isa) {
    hits.assign(rays.size(), Hit{});
    const std::vector<TriBlock> blocks = transpose(scene);
    const Context ctx{scene, rays, hits, blocks};
    const bool avx2 = isa != BruteForceIsa::Sse2 && brute_force_has_avx2();
    const size_t n_blocks = (rays.size() + kRayBlock - 1) / kRayBlock;
    tbb::parallel_for(size_t(0), n_blocks, [&](size_t block) {
        const size_t r0 = block * kRayBlock, r1 = std::min(rays.size(), r0 + kRayBlock);
        if (avx2)
            trace_ray_block_avx2(ctx, r0, r1);
        else
            trace_ray_block_sse2(ctx, r0, r1);
    });
}

}  // namespace detail

void brute_force_closest_batch(const Scene& scene, const std::vector<Ray>& rays,
                               std::vector<Hit>& hits) {
    detail::brute_force_closest_batch(scene, rays, hits, detail::BruteForceIsa::Auto);
}

}  // namespace accelscope
