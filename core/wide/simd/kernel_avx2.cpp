// The BVH4 and BVH8 kernels for AVX2 (compiled with -mavx2 -mfma -ffp-contract=off:
// core/CMakeLists.txt; the FMA unit is never used for the tests' arithmetic).
#include "core/wide/simd/lanes_avx.h"
#include "core/wide/simd/lanes_sse.h"
#include "core/wide/simd/wide_kernel_impl.h"

namespace accelscope::simd {

WideKernel kernel_avx2_w4() { return {"avx2", closest<Lanes4>, any<Lanes4>}; }
WideKernel kernel_avx2_w8() { return {"avx2", closest<Lanes8>, any<Lanes8>}; }

}  // namespace accelscope::simd
