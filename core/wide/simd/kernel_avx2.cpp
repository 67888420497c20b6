// The BVH4 and BVH8 kernels for AVX2 (compiled with -mavx2 -mfma -ffp-contract=off:
// core/CMakeLists.txt; the FMA unit is never used for the tests' arithmetic).
#include "core/wide/simd/lanes_avx.h"
#include "core/wide/simd/lanes_sse.h"
#include "core/wide/simd/wide_kernel_impl.h"
#include "core/wide/simd/wide_packet_impl.h"

namespace accelscope::simd {

WideKernel kernel_avx2_w4() {
    return {"avx2", closest<Lanes4>, any<Lanes4>, closest_n<Lanes4>, closest_stream<Lanes4>};
}
WideKernel kernel_avx2_w8() {
    return {"avx2", closest<Lanes8>, any<Lanes8>, closest_n<Lanes8>, closest_stream<Lanes8>};
}

PacketKernel packet_avx2(int width) {
    return {"avx2, 8 rays", 8, width == 8 ? closest_packet<8, Lanes8> : closest_packet<4, Lanes8>};
}

}  // namespace accelscope::simd
