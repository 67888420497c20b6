#pragma once
// The wide BVH's rows of the traversal table (core/accel/traversals.cpp): the reference traversal
// and the SIMD kernel. The kernel serves the fast paths; counting and observing observers run
// the reference, which visits the same nodes and tests the same triangles in the same order.
#include <type_traits>

#include "core/wide/simd/kernel_dispatch.h"
#include "core/wide/wide_traverse.h"

namespace accelscope {

template <int W>
struct WideSimdTraversal {
    using Structure = WideBvh<W>;
    template <class O>
    static bool closest(const Structure& b, const Triangle* t, const Ray& r, Hit& h, O& o) {
        if constexpr (std::is_same_v<O, NullObserver>)
            return intersect_closest_simd<W>(b, t, r, h);
        else
            return intersect_closest_wide<W>(b, t, r, h, o);
    }
    template <class O>
    static bool any(const Structure& b, const Triangle* t, const Ray& r, O& o) {
        if constexpr (std::is_same_v<O, NullObserver>)
            return intersect_any_simd<W>(b, t, r);
        else
            return intersect_any_wide<W>(b, t, r, o);
    }
    static void closest_batch(const Structure& b, const Triangle* t, const Ray* r, Hit* h,
                              size_t n) {
        intersect_closest_simd_batch<W>(b, t, r, h, n);
    }
};

// The packet traversal: a batch goes in packets of packet_size() consecutive rays (coherent when
// they are neighbouring pixels); single rays and observed runs as WideSimdTraversal.
template <int W>
struct WidePacketTraversal : WideSimdTraversal<W> {
    static void closest_batch(const WideBvh<W>& b, const Triangle* t, const Ray* r, Hit* h,
                              size_t n) {
        intersect_closest_packets<W>(b, t, r, h, n);
    }
};

// The stream traversal: a batch goes through the stream kernel (rays interleaved per thread);
// single rays and observed runs as WideSimdTraversal.
template <int W>
struct WideStreamTraversal : WideSimdTraversal<W> {
    static void closest_batch(const WideBvh<W>& b, const Triangle* t, const Ray* r, Hit* h,
                              size_t n) {
        intersect_closest_stream<W>(b, t, r, h, n);
    }
};

}  // namespace accelscope
