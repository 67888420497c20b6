#pragma once
// The wide BVH's single-ray SIMD kernels, one set per instruction set, each compiled in its own
// file with that file's flags (kernel_sse42.cpp, kernel_avx2.cpp, kernel_avx512.cpp) and chosen
// at run time (kernel_dispatch.cpp). Plain data only, so the ISA files include nothing that
// other files compile differently.
#include <cstddef>
#include <cstdint>

namespace accelscope::simd {

// accelscope::Ray and Hit as plain floats, copied in and out (kernel_dispatch.cpp).
struct KRay {
    float o[3];
    float tmin;
    float d[3];
    float tmax;
};
struct KHit {
    float t, u, v;
    uint32_t prim;
};

// The scalar watertight test of one triangle (core/geometry/triangle.h), for the rare lane
// whose edge function is exactly 0 and must be redone in double as the scalar test does.
using TriangleFallback = bool (*)(const void* tris, uint32_t prim, const KRay& ray, float tmin,
                                  float tmax, float* t_u_v);

// What a kernel reads: WideBvh<W>'s arrays and the scene's triangles.
struct WideView {
    const void* nodes;
    const void* blocks;
    const void* tris;
    TriangleFallback fallback;
};

// Rays a stream kernel keeps in flight per thread (wide_kernel_impl.h).
inline constexpr int kStreamRaysInFlight = 4;

struct WideKernel {
    const char* name;  // "avx2", as bench and the explorer print it
    bool (*closest)(const WideView& v, const KRay& ray, KHit& hit);
    bool (*any)(const WideView& v, const KRay& ray);
    // n rays one after another (the kernel resolved once for the batch).
    void (*closest_n)(const WideView& v, const KRay* rays, KHit* hits, size_t n);
    // n rays as a stream: a few in flight at once, interleaved step by step.
    void (*closest_stream)(const WideView& v, const KRay* rays, KHit* hits, size_t n);
};

// The packet kernel (wide_packet_impl.h) of a node width and a packet size: the closest hits
// of `count` <= rays consecutive rays, traced together.
struct PacketKernel {
    const char* name;  // "avx512, 16 rays"
    int rays;
    void (*closest)(const WideView& v, const KRay* rays, KHit* hits, int count);
};

PacketKernel packet_avx2(int width);              // 8 rays
PacketKernel packet_avx512(int width, int rays);  // 8 or 16 rays

// The kernels each ISA file defines (null closest: that file has none for the width).
WideKernel kernel_sse42_w4();
WideKernel kernel_avx2_w4();
WideKernel kernel_avx2_w8();
WideKernel kernel_avx512_w8();

}  // namespace accelscope::simd
