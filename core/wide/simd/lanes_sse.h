#pragma once
// 4 float lanes in SSE registers, the lane type of the BVH4 kernels (wide_kernel_impl.h); the
// files that include it are compiled with -msse4.2 or -mavx2 (which encodes the same as VEX).
#include <immintrin.h>

#include <cstdint>

namespace accelscope::simd {
namespace {

struct Lanes4 {
    static constexpr int W = 4;
    using F = __m128;
    static F load(const float* p) { return _mm_load_ps(p); }
    static void store(float* p, F v) { _mm_store_ps(p, v); }
    static F set1(float x) { return _mm_set1_ps(x); }
    static F add(F a, F b) { return _mm_add_ps(a, b); }
    static F sub(F a, F b) { return _mm_sub_ps(a, b); }
    static F mul(F a, F b) { return _mm_mul_ps(a, b); }
    static F div(F a, F b) { return _mm_div_ps(a, b); }
    static F max(F a, F b) { return _mm_max_ps(a, b); }
    static F min(F a, F b) { return _mm_min_ps(a, b); }
    static F lt(F a, F b) { return _mm_cmplt_ps(a, b); }
    static F le(F a, F b) { return _mm_cmple_ps(a, b); }
    static F gt(F a, F b) { return _mm_cmpgt_ps(a, b); }
    static F ge(F a, F b) { return _mm_cmpge_ps(a, b); }
    static F eq(F a, F b) { return _mm_cmpeq_ps(a, b); }
    static F and_(F a, F b) { return _mm_and_ps(a, b); }
    static F or_(F a, F b) { return _mm_or_ps(a, b); }
    static F xor_(F a, F b) { return _mm_xor_ps(a, b); }
    static int mask(F m) { return _mm_movemask_ps(m); }
    static int mask_eq_u32(const uint32_t* p, uint32_t v) {
        const __m128i x = _mm_load_si128(reinterpret_cast<const __m128i*>(p));
        return _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(x, _mm_set1_epi32(int(v)))));
    }
    // The keys (wide_order.h) of the lanes in `m`, lowest lane first; returns their number.
    static int compact_keys(F t_entry, int m, uint32_t* out) {
        alignas(16) uint32_t k[4];
        const __m128i bits = _mm_and_si128(_mm_castps_si128(t_entry), _mm_set1_epi32(~3));
        _mm_store_si128(reinterpret_cast<__m128i*>(k),
                        _mm_or_si128(bits, _mm_setr_epi32(0, 1, 2, 3)));
        int n = 0;
        for (; m; m &= m - 1) out[n++] = k[__builtin_ctz(unsigned(m))];
        return n;
    }
};

}  // namespace
}  // namespace accelscope::simd
