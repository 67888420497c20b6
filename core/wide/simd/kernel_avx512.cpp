// The BVH8 kernel for AVX-512 (F, VL, DQ, BW; compiled with those flags and -ffp-contract=off:
// core/CMakeLists.txt): 8 lanes in ymm registers with the hit children's keys compressed in one
// instruction.
#define ACCELSCOPE_AVX512_COMPRESS 1
#include "core/wide/simd/lanes_avx.h"
#include "core/wide/simd/lanes_avx512.h"
#include "core/wide/simd/wide_kernel_impl.h"
#include "core/wide/simd/wide_packet_impl.h"

namespace accelscope::simd {

WideKernel kernel_avx512_w8() {
    return {"avx512", closest<Lanes8>, any<Lanes8>, closest_n<Lanes8>, closest_stream<Lanes8>};
}

PacketKernel packet_avx512(int width, int rays) {
    if (rays == 16)
        return {"avx512, 16 rays", 16,
                width == 8 ? closest_packet<8, Lanes16> : closest_packet<4, Lanes16>};
    return {"avx512, 8 rays", 8,
            width == 8 ? closest_packet<8, Lanes8> : closest_packet<4, Lanes8>};
}

}  // namespace accelscope::simd
