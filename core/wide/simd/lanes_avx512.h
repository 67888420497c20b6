#pragma once
// 16 float lanes in zmm registers, the ray lanes of the 16-ray packet kernel
// (wide_packet_impl.h), compiled with AVX-512 F, DQ: comparisons give a k mask, turned into an
// all-ones lane vector (vpmovm2d) so the kernel's code is the one of the 8-lane type.
#include <immintrin.h>

#include <cstdint>

namespace accelscope::simd {
namespace {

struct Lanes16 {
    static constexpr int W = 16;
    using F = __m512;
    static F load(const float* p) { return _mm512_load_ps(p); }
    static void store(float* p, F v) { _mm512_store_ps(p, v); }
    static F set1(float x) { return _mm512_set1_ps(x); }
    static F add(F a, F b) { return _mm512_add_ps(a, b); }
    static F sub(F a, F b) { return _mm512_sub_ps(a, b); }
    static F mul(F a, F b) { return _mm512_mul_ps(a, b); }
    static F div(F a, F b) { return _mm512_div_ps(a, b); }
    static F max(F a, F b) { return _mm512_max_ps(a, b); }  // a > b ? a : b, as maxps
    static F min(F a, F b) { return _mm512_min_ps(a, b); }
    static F of(__mmask16 k) { return _mm512_castsi512_ps(_mm512_movm_epi32(k)); }
    static __mmask16 k(F m) { return _mm512_movepi32_mask(_mm512_castps_si512(m)); }
    static F lt(F a, F b) { return of(_mm512_cmp_ps_mask(a, b, _CMP_LT_OQ)); }
    static F le(F a, F b) { return of(_mm512_cmp_ps_mask(a, b, _CMP_LE_OQ)); }
    static F gt(F a, F b) { return of(_mm512_cmp_ps_mask(a, b, _CMP_GT_OQ)); }
    static F ge(F a, F b) { return of(_mm512_cmp_ps_mask(a, b, _CMP_GE_OQ)); }
    static F eq(F a, F b) { return of(_mm512_cmp_ps_mask(a, b, _CMP_EQ_OQ)); }
    static F and_(F a, F b) { return _mm512_and_ps(a, b); }
    static F or_(F a, F b) { return _mm512_or_ps(a, b); }
    static F xor_(F a, F b) { return _mm512_xor_ps(a, b); }
    static int mask(F m) { return int(k(m)); }
    static F blend(F a, F b, F m) { return _mm512_mask_blend_ps(k(m), a, b); }  // m ? b : a
    static F lt_u32(uint32_t s, const uint32_t* p) {
        return of(_mm512_cmplt_epu32_mask(_mm512_set1_epi32(int(s)),
                                          _mm512_load_si512(reinterpret_cast<const void*>(p))));
    }
};

}  // namespace
}  // namespace accelscope::simd
