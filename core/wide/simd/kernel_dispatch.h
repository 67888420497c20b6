#pragma once
// The SIMD kernel chosen for a width and an ISA (core/simd/isa.h), and the single-ray entry
// points that run it on a WideBvh; without a kernel for the pair they run the reference
// traversal (core/wide/wide_traverse.h), which gives the same hits.
#include <string>

#include "core/geometry/triangle.h"
#include "core/simd/isa.h"
#include "core/wide/simd/wide_kernels.h"
#include "core/wide/wide_bvh.h"

namespace accelscope {

// The kernel of `width` (4 or 8) for `isa`: the widest one this ISA can run (BVH4 under
// AVX-512 runs the AVX2 kernel; BVH8 under SSE4.2 or scalar has none: closest is null).
const simd::WideKernel& wide_kernel(int width, Isa isa);
// "avx2", or "scalar (sse4.2 has no 8-wide kernel)": what bench and the explorer print.
std::string wide_kernel_label(int width, Isa isa);

// The packet size of the packet traversal (--packet-size 8 or 16), process-wide as the ISA is.
void set_packet_size(int rays);
int packet_size();
// The packet kernel of `width` for `isa` and `rays` (8: AVX2 or AVX-512; 16: AVX-512), or one
// with null closest: the rays are then traced one by one by the single-ray kernel.
simd::PacketKernel packet_kernel(int width, Isa isa, int rays);
std::string packet_kernel_label(int width, Isa isa, int rays);

// Closest hits of n rays in packets of packet_size() consecutive rays.
template <int W>
void intersect_closest_packets(const WideBvh<W>& b, const Triangle* tris, const Ray* rays,
                               Hit* hits, size_t n);

// Closest hits of n rays by the single-ray kernel, resolved once for the batch.
template <int W>
void intersect_closest_simd_batch(const WideBvh<W>& b, const Triangle* tris, const Ray* rays,
                                  Hit* hits, size_t n);
// Closest hits of n rays as streams (simd::kStreamRaysInFlight rays interleaved per thread).
template <int W>
void intersect_closest_stream(const WideBvh<W>& b, const Triangle* tris, const Ray* rays, Hit* hits,
                              size_t n);
std::string stream_kernel_label(int width, Isa isa);

template <int W>
bool intersect_closest_simd(const WideBvh<W>& b, const Triangle* tris, const Ray& ray, Hit& hit);
template <int W>
bool intersect_any_simd(const WideBvh<W>& b, const Triangle* tris, const Ray& ray);

}  // namespace accelscope
