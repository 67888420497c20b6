#pragma once
// 8 float lanes in AVX registers, the lane type of the BVH8 kernels (wide_kernel_impl.h);
// compiled with -mavx2 -mfma, or with AVX-512VL, where the hit lanes' keys are gathered by one
// compress instruction (ACCELSCOPE_AVX512_COMPRESS).
#include <immintrin.h>

#include <cstdint>

namespace accelscope::simd {
namespace {

struct Lanes8 {
    static constexpr int W = 8;
    using F = __m256;
    static F load(const float* p) { return _mm256_load_ps(p); }
    static void store(float* p, F v) { _mm256_store_ps(p, v); }
    static F set1(float x) { return _mm256_set1_ps(x); }
    static F add(F a, F b) { return _mm256_add_ps(a, b); }
    static F sub(F a, F b) { return _mm256_sub_ps(a, b); }
    static F mul(F a, F b) { return _mm256_mul_ps(a, b); }
    static F div(F a, F b) { return _mm256_div_ps(a, b); }
    static F max(F a, F b) { return _mm256_max_ps(a, b); }
    static F min(F a, F b) { return _mm256_min_ps(a, b); }
    static F lt(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
    static F le(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
    static F gt(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
    static F ge(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_GE_OQ); }
    static F eq(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
    static F and_(F a, F b) { return _mm256_and_ps(a, b); }
    static F or_(F a, F b) { return _mm256_or_ps(a, b); }
    static F xor_(F a, F b) { return _mm256_xor_ps(a, b); }
    static int mask(F m) { return _mm256_movemask_ps(m); }
    static F blend(F a, F b, F m) { return _mm256_blendv_ps(a, b, m); }  // m ? b : a
    // s < p[i], unsigned, per lane.
    static F lt_u32(uint32_t s, const uint32_t* p) {
        const __m256i bias = _mm256_set1_epi32(int(0x80000000u));
        const __m256i a = _mm256_xor_si256(_mm256_set1_epi32(int(s)), bias);
        const __m256i b =
            _mm256_xor_si256(_mm256_load_si256(reinterpret_cast<const __m256i*>(p)), bias);
        return _mm256_castsi256_ps(_mm256_cmpgt_epi32(b, a));
    }
    static int mask_eq_u32(const uint32_t* p, uint32_t v) {
        const __m256i x = _mm256_load_si256(reinterpret_cast<const __m256i*>(p));
        return _mm256_movemask_ps(
            _mm256_castsi256_ps(_mm256_cmpeq_epi32(x, _mm256_set1_epi32(int(v)))));
    }
    static __m256i keys(F t_entry) {
        const __m256i bits = _mm256_and_si256(_mm256_castps_si256(t_entry), _mm256_set1_epi32(~7));
        return _mm256_or_si256(bits, _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    }
    // The keys (wide_order.h) of the lanes in `m`, lowest lane first; returns their number.
    static int compact_keys(F t_entry, int m, uint32_t* out) {
#ifdef ACCELSCOPE_AVX512_COMPRESS
        // Compressed in a register, then stored: the compress-to-memory form is microcoded and
        // slow on AMD Zen 4 (the profile had it as the kernel's costliest instruction).
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out),
                            _mm256_maskz_compress_epi32(__mmask8(m), keys(t_entry)));
        return __builtin_popcount(unsigned(m));
#else
        alignas(32) uint32_t k[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(k), keys(t_entry));
        int n = 0;
        for (; m; m &= m - 1) out[n++] = k[__builtin_ctz(unsigned(m))];
        return n;
#endif
    }
};

}  // namespace
}  // namespace accelscope::simd
