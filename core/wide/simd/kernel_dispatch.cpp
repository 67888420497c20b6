#include "core/wide/simd/kernel_dispatch.h"

#include <algorithm>
#include <atomic>

#include "core/wide/wide_traverse.h"

namespace accelscope {

namespace {

simd::KRay to_kernel(const Ray& r) {
    return {{r.origin.x, r.origin.y, r.origin.z}, r.tmin, {r.dir.x, r.dir.y, r.dir.z}, r.tmax};
}

bool triangle_fallback(const void* tris, uint32_t prim, const simd::KRay& r, float tmin, float tmax,
                       float* t_u_v) {
    Ray ray;
    ray.origin = {r.o[0], r.o[1], r.o[2]};
    ray.dir = {r.d[0], r.d[1], r.d[2]};
    ray.tmin = r.tmin;
    ray.tmax = r.tmax;
    TriangleHit th;
    if (!intersect_triangle(WatertightRay(ray), static_cast<const Triangle*>(tris)[prim], tmin,
                            tmax, th))
        return false;
    t_u_v[0] = th.t;
    t_u_v[1] = th.u;
    t_u_v[2] = th.v;
    return true;
}

struct Table {
    simd::WideKernel scalar{"scalar", nullptr, nullptr, nullptr, nullptr};
    simd::WideKernel k[2][4];  // [width 4, 8][Isa]
    Table() {
        const simd::WideKernel sse4 = simd::kernel_sse42_w4(), avx4 = simd::kernel_avx2_w4(),
                               avx8 = simd::kernel_avx2_w8(), avx512_8 = simd::kernel_avx512_w8();
        k[0][size_t(Isa::Scalar)] = scalar;
        k[0][size_t(Isa::Sse42)] = sse4;
        k[0][size_t(Isa::Avx2)] = avx4;
        k[0][size_t(Isa::Avx512)] = avx4;
        k[1][size_t(Isa::Scalar)] = scalar;
        k[1][size_t(Isa::Sse42)] = scalar;
        k[1][size_t(Isa::Avx2)] = avx8;
        k[1][size_t(Isa::Avx512)] = avx512_8;
    }
};

const Table& table() {
    static const Table t;
    return t;
}

template <int W>
simd::WideView view_of(const WideBvh<W>& b, const Triangle* tris) {
    return {b.nodes.data(), b.blocks.data(), tris, triangle_fallback};
}

}  // namespace

const simd::WideKernel& wide_kernel(int width, Isa isa) {
    return table().k[width == 8 ? 1 : 0][size_t(isa)];
}

std::string wide_kernel_label(int width, Isa isa) {
    const simd::WideKernel& k = wide_kernel(width, isa);
    std::string s = k.name;
    if (k.name != std::string(isa_name(isa))) {
        s += " (";
        s += isa_name(isa);
        s += k.closest ? " runs the " : " has no ";
        s += std::to_string(width);
        s += k.closest ? "-wide kernel of " : "-wide kernel";
        if (k.closest) s += k.name;
        s += ")";
    }
    return s;
}

namespace {
std::atomic<int> g_packet_size{8};
}  // namespace

void set_packet_size(int rays) { g_packet_size.store(rays == 16 ? 16 : 8); }
int packet_size() { return g_packet_size.load(std::memory_order_relaxed); }

simd::PacketKernel packet_kernel(int width, Isa isa, int rays) {
    if (isa == Isa::Avx512) return simd::packet_avx512(width, rays);
    if (isa == Isa::Avx2 && rays == 8) return simd::packet_avx2(width);
    return {"none", rays, nullptr};
}

std::string packet_kernel_label(int width, Isa isa, int rays) {
    const simd::PacketKernel k = packet_kernel(width, isa, rays);
    if (k.closest) return k.name;
    std::string s = "single-ray ";
    s += wide_kernel_label(width, isa);
    s += " (";
    s += isa_name(isa);
    s += " has no ";
    s += std::to_string(rays);
    s += "-ray packet kernel)";
    return s;
}

template <int W>
void intersect_closest_packets(const WideBvh<W>& b, const Triangle* tris, const Ray* rays,
                               Hit* hits, size_t n) {
    const simd::PacketKernel k = packet_kernel(W, active_isa(), packet_size());
    if (!k.closest || b.empty()) {
        for (size_t i = 0; i < n; ++i) intersect_closest_simd<W>(b, tris, rays[i], hits[i]);
        return;
    }
    const simd::WideView view = view_of(b, tris);
    simd::KRay r[16];
    simd::KHit h[16];
    for (size_t i = 0; i < n; i += size_t(k.rays)) {
        const int count = int(std::min(n - i, size_t(k.rays)));
        for (int j = 0; j < count; ++j) {
            r[j] = to_kernel(rays[i + size_t(j)]);
            const Hit& in = hits[i + size_t(j)];
            h[j] = {in.t, in.u, in.v, in.prim};
        }
        k.closest(view, r, h, count);
        for (int j = 0; j < count; ++j) {
            Hit& out = hits[i + size_t(j)];
            out.t = h[j].t;
            out.u = h[j].u;
            out.v = h[j].v;
            out.prim = h[j].prim;
        }
    }
}

// A batch through one of the kernel's batch entries, converted 64 rays at a time.
template <int W>
void run_batch(const WideBvh<W>& b, const Triangle* tris, const Ray* rays, Hit* hits, size_t n,
               void (*kernel)(const simd::WideView&, const simd::KRay*, simd::KHit*, size_t)) {
    if (!kernel || b.empty()) {
        for (size_t i = 0; i < n; ++i) intersect_closest_simd<W>(b, tris, rays[i], hits[i]);
        return;
    }
    const simd::WideView view = view_of(b, tris);
    constexpr size_t kBatch = 64;
    simd::KRay r[kBatch];
    simd::KHit h[kBatch];
    for (size_t i = 0; i < n; i += kBatch) {
        const size_t count = std::min(n - i, kBatch);
        for (size_t j = 0; j < count; ++j) {
            r[j] = to_kernel(rays[i + j]);
            const Hit& in = hits[i + j];
            h[j] = {in.t, in.u, in.v, in.prim};
        }
        kernel(view, r, h, count);
        for (size_t j = 0; j < count; ++j) {
            Hit& out = hits[i + j];
            out.t = h[j].t;
            out.u = h[j].u;
            out.v = h[j].v;
            out.prim = h[j].prim;
        }
    }
}

template <int W>
void intersect_closest_stream(const WideBvh<W>& b, const Triangle* tris, const Ray* rays, Hit* hits,
                              size_t n) {
    run_batch(b, tris, rays, hits, n, wide_kernel(W, active_isa()).closest_stream);
}

template <int W>
void intersect_closest_simd_batch(const WideBvh<W>& b, const Triangle* tris, const Ray* rays,
                                  Hit* hits, size_t n) {
    run_batch(b, tris, rays, hits, n, wide_kernel(W, active_isa()).closest_n);
}

std::string stream_kernel_label(int width, Isa isa) {
    const simd::WideKernel& k = wide_kernel(width, isa);
    if (!k.closest_stream) return wide_kernel_label(width, isa);
    return wide_kernel_label(width, isa) + ", " + std::to_string(simd::kStreamRaysInFlight) +
           " rays in flight";
}

template <int W>
bool intersect_closest_simd(const WideBvh<W>& b, const Triangle* tris, const Ray& ray, Hit& hit) {
    const simd::WideKernel& k = wide_kernel(W, active_isa());
    if (!k.closest || b.empty()) {
        NullObserver obs;
        return intersect_closest_wide<W>(b, tris, ray, hit, obs);
    }
    simd::KHit h{hit.t, hit.u, hit.v, hit.prim};
    const bool found = k.closest(view_of(b, tris), to_kernel(ray), h);
    hit.t = h.t;
    hit.u = h.u;
    hit.v = h.v;
    hit.prim = h.prim;
    return found;
}

template <int W>
bool intersect_any_simd(const WideBvh<W>& b, const Triangle* tris, const Ray& ray) {
    const simd::WideKernel& k = wide_kernel(W, active_isa());
    if (!k.any || b.empty()) {
        NullObserver obs;
        return intersect_any_wide<W>(b, tris, ray, obs);
    }
    return k.any(view_of(b, tris), to_kernel(ray));
}

template bool intersect_closest_simd<4>(const Bvh4&, const Triangle*, const Ray&, Hit&);
template bool intersect_closest_simd<8>(const Bvh8&, const Triangle*, const Ray&, Hit&);
template bool intersect_any_simd<4>(const Bvh4&, const Triangle*, const Ray&);
template bool intersect_any_simd<8>(const Bvh8&, const Triangle*, const Ray&);
template void intersect_closest_simd_batch<4>(const Bvh4&, const Triangle*, const Ray*, Hit*,
                                              size_t);
template void intersect_closest_simd_batch<8>(const Bvh8&, const Triangle*, const Ray*, Hit*,
                                              size_t);
template void intersect_closest_stream<4>(const Bvh4&, const Triangle*, const Ray*, Hit*, size_t);
template void intersect_closest_stream<8>(const Bvh8&, const Triangle*, const Ray*, Hit*, size_t);
template void intersect_closest_packets<4>(const Bvh4&, const Triangle*, const Ray*, Hit*, size_t);
template void intersect_closest_packets<8>(const Bvh8&, const Triangle*, const Ray*, Hit*, size_t);

}  // namespace accelscope
