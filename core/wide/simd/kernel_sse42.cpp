// The BVH4 kernel for SSE4.2 (compiled with -msse4.2 -ffp-contract=off: core/CMakeLists.txt).
#include "core/wide/simd/lanes_sse.h"
#include "core/wide/simd/wide_kernel_impl.h"

namespace accelscope::simd {

WideKernel kernel_sse42_w4() {
    return {"sse4.2", closest<Lanes4>, any<Lanes4>, closest_n<Lanes4>, closest_stream<Lanes4>};
}

}  // namespace accelscope::simd
