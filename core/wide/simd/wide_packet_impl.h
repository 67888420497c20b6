#pragma once
// The packet kernel (Wald et al. 2001 over a wide BVH, as Embree's rtcIntersect8): P coherent rays,
// one per lane of R, traverse together. A node's child boxes are tested one child at a time
// against all active rays; a child is entered with the mask of rays that hit it; popped entries
// are culled per ray against each ray's closest hit; a packet whose rays all miss a node stops
// there. Triangles are tested one at a time against all active rays with the scalar watertight
// test's float operations lane by lane (each ray's own axis permutation selected by blends), so
// every ray gets the single-ray kernels' hit. Included only by the per-ISA files.
#include <cstdint>
#include <cstring>

#include "core/geometry/slab_scale.h"
#include "core/wide/simd/wide_kernel_impl.h"
#include "core/wide/simd/wide_kernels.h"
#include "core/wide/wide_layout.h"

namespace accelscope::simd {
namespace {

template <class R>
struct PacketRays {
    static constexpr int P = R::W;
    using F = typename R::F;
    F o[3], inv[3], tmin;
    F neg[3];                        // direction sign per axis (all ones where negative)
    F kx1, kx2, ky1, ky2, kz1, kz2;  // the watertight permutation: k == 1, k == 2 masks
    F sx, sy, sz;
    alignas(64) float t[P], u[P], v[P];
    alignas(64) uint32_t prim[P];
    KRay ray[P];
    int valid;
    int precise;  // rays whose every triangle test is the scalar (double) one
};

template <class R>
inline typename R::F lane_mask(int m) {
    alignas(64) float f[R::W];
    for (int i = 0; i < R::W; ++i) {
        const uint32_t bits = (m >> i) & 1 ? 0xffffffffu : 0u;
        std::memcpy(&f[i], &bits, 4);
    }
    return R::load(f);
}

template <class R>
void setup_packet(PacketRays<R>& p, const KRay* rays, const KHit* hits, int count) {
    constexpr int P = R::W;
    alignas(64) float o[3][P], inv[3][P], tmin[P], sx[P], sy[P], sz[P];
    int negm[3] = {0, 0, 0}, k1[3] = {0, 0, 0}, k2[3] = {0, 0, 0};
    p.valid = count >= P ? (1 << P) - 1 : (1 << count) - 1;
    p.precise = 0;
    for (int i = 0; i < P; ++i) {
        const bool used = i < count;
        const KRay r = used ? rays[i] : KRay{{0, 0, 0}, 1.0f, {1, 0, 0}, 0.0f};
        p.ray[i] = r;
        const RaySetup s = setup_ray<4>(r);
        for (int a = 0; a < 3; ++a) {
            o[a][i] = r.o[a];
            inv[a][i] = s.inv[a];
            negm[a] |= int(sign_bit(r.d[a])) << i;
        }
        const int k[3] = {s.kx, s.ky, s.kz};
        for (int j = 0; j < 3; ++j) {
            k1[j] |= int(k[j] == 1) << i;
            k2[j] |= int(k[j] == 2) << i;
        }
        sx[i] = s.sx;
        sy[i] = s.sy;
        sz[i] = s.sz;
        p.precise |= int(used && s.precise) << i;
        tmin[i] = r.tmin;
        const KHit h = used ? hits[i] : KHit{0.0f, 0.0f, 0.0f, kWideEmpty};
        p.t[i] = r.tmax < h.t ? r.tmax : h.t;
        p.u[i] = h.u;
        p.v[i] = h.v;
        p.prim[i] = h.prim;
    }
    for (int a = 0; a < 3; ++a) {
        p.o[a] = R::load(o[a]);
        p.inv[a] = R::load(inv[a]);
        p.neg[a] = lane_mask<R>(negm[a]);
    }
    p.kx1 = lane_mask<R>(k1[0]);
    p.kx2 = lane_mask<R>(k2[0]);
    p.ky1 = lane_mask<R>(k1[1]);
    p.ky2 = lane_mask<R>(k2[1]);
    p.kz1 = lane_mask<R>(k1[2]);
    p.kz2 = lane_mask<R>(k2[2]);
    p.sx = R::load(sx);
    p.sy = R::load(sy);
    p.sz = R::load(sz);
    p.tmin = R::load(tmin);
}

// Component k (per lane: 0, 1 or 2 by the masks) of (x, y, z).
template <class R>
inline typename R::F pick(typename R::F x, typename R::F y, typename R::F z, typename R::F k1,
                          typename R::F k2) {
    return R::blend(R::blend(x, y, k1), z, k2);
}

// One child box against every ray (intersect_box per lane); returns the rays in `active` hit.
template <int W, class R>
inline int packet_box(const WideNode<W>& n, int l, const PacketRays<R>& p, int active,
                      typename R::F& t_entry) {
    using F = typename R::F;
    const F scale = R::set1(kSlabFarScale);
    F t0 = p.tmin, t1 = R::mul(R::load(p.t), scale);
    for (int a = 0; a < 3; ++a) {
        const F lo = R::set1(n.bmin[a][l]), hi = R::set1(n.bmax[a][l]);
        const F near_b = R::blend(lo, hi, p.neg[a]), far_b = R::blend(hi, lo, p.neg[a]);
        const F tn = R::mul(R::sub(near_b, p.o[a]), p.inv[a]);
        const F tf = R::mul(R::mul(R::sub(far_b, p.o[a]), p.inv[a]), scale);
        t0 = R::max(tn, t0);
        t1 = R::min(tf, t1);
    }
    t_entry = t0;
    return R::mask(R::le(t0, t1)) & active;
}

// One triangle (lane j of a block) against every ray in `active`: closer hits replace the rays'.
template <int W, class R>
inline void packet_triangle(const TriBlock<W>& blk, int j, PacketRays<R>& p, int active,
                            const WideView& view) {
    using F = typename R::F;
    const auto comp = [&](int vert, int axis) { return R::set1(blk.v[vert][axis][j]); };
    F kx[3], ky[3], kz[3];  // vertex a, b, c minus the origin, permuted per ray
    for (int vert = 0; vert < 3; ++vert) {
        const F x = R::sub(comp(vert, 0), p.o[0]), y = R::sub(comp(vert, 1), p.o[1]),
                z = R::sub(comp(vert, 2), p.o[2]);
        kx[vert] = pick<R>(x, y, z, p.kx1, p.kx2);
        ky[vert] = pick<R>(x, y, z, p.ky1, p.ky2);
        kz[vert] = pick<R>(x, y, z, p.kz1, p.kz2);
    }
    const F ax = R::sub(kx[0], R::mul(p.sx, kz[0])), ay = R::sub(ky[0], R::mul(p.sy, kz[0]));
    const F bx = R::sub(kx[1], R::mul(p.sx, kz[1])), by = R::sub(ky[1], R::mul(p.sy, kz[1]));
    const F cx = R::sub(kx[2], R::mul(p.sx, kz[2])), cy = R::sub(ky[2], R::mul(p.sy, kz[2]));
    const F u = R::sub(R::mul(cx, by), R::mul(cy, bx));
    const F v = R::sub(R::mul(ax, cy), R::mul(ay, cx));
    const F w = R::sub(R::mul(bx, ay), R::mul(by, ax));
    const F zero = R::set1(0.0f);
    const int redo =
        (R::mask(R::or_(R::or_(R::eq(u, zero), R::eq(v, zero)), R::eq(w, zero))) | p.precise) &
        active;
    const F neg = R::or_(R::or_(R::lt(u, zero), R::lt(v, zero)), R::lt(w, zero));
    const F pos = R::or_(R::or_(R::gt(u, zero), R::gt(v, zero)), R::gt(w, zero));
    const F det = R::add(R::add(u, v), w);
    const int rejected = R::mask(R::and_(neg, pos)) | R::mask(R::eq(det, zero));
    const F az = R::mul(p.sz, kz[0]), bz = R::mul(p.sz, kz[1]), cz = R::mul(p.sz, kz[2]);
    F t_scaled = R::add(R::add(R::mul(u, az), R::mul(v, bz)), R::mul(w, cz));
    const F flip = R::and_(R::lt(det, zero), R::set1(-0.0f));
    const F det_abs = R::xor_(det, flip);
    t_scaled = R::xor_(t_scaled, flip);
    const F tmax = R::load(p.t);
    const F lo = R::sub(R::mul(R::mul(p.tmin, det_abs), R::set1(1.0f - 1e-6f)), R::set1(1e-30f));
    const F hi = R::mul(R::mul(tmax, det_abs), R::set1(1.0f + 1e-6f));
    const F inv_det = R::div(R::set1(1.0f), det_abs);
    const F t = R::mul(t_scaled, inv_det);
    const F pass = R::and_(R::and_(R::ge(t_scaled, lo), R::le(t_scaled, hi)),
                           R::and_(R::ge(t, p.tmin), R::le(t, tmax)));
    const uint32_t prim = blk.prim[j];
    // closer(): a smaller t, or the same t and a smaller id.
    const F prim_smaller = R::lt_u32(prim, p.prim);
    const F closer = R::or_(R::lt(t, tmax), R::and_(R::eq(t, tmax), prim_smaller));
    const int take = R::mask(R::and_(pass, closer)) & active & ~rejected & ~redo;
    if (take) {
        const F m = lane_mask<R>(take);
        R::store(p.t, R::blend(tmax, t, m));
        R::store(p.u, R::blend(R::load(p.u), R::mul(R::xor_(v, flip), inv_det), m));
        R::store(p.v, R::blend(R::load(p.v), R::mul(R::xor_(w, flip), inv_det), m));
        for (int i = take; i; i &= i - 1) p.prim[__builtin_ctz(unsigned(i))] = prim;
    }
    for (int i = redo; i; i &= i - 1) {
        const int r = __builtin_ctz(unsigned(i));
        float tuv[3];
        if (view.fallback(view.tris, prim, p.ray[r], p.ray[r].tmin, p.t[r], tuv) &&
            (tuv[0] < p.t[r] || (tuv[0] == p.t[r] && prim < p.prim[r]))) {
            p.t[r] = tuv[0];
            p.u[r] = tuv[1];
            p.v[r] = tuv[2];
            p.prim[r] = prim;
        }
    }
}

// Closest hits of up to P rays (count) as one packet; hits in and out as the single-ray kernel's.
template <int W, class R>
void closest_packet(const WideView& view, const KRay* rays, KHit* hits, int count) {
    using F = typename R::F;
    const auto* nodes = static_cast<const WideNode<W>*>(view.nodes);
    const auto* blocks = static_cast<const TriBlock<W>*>(view.blocks);
    PacketRays<R> p;
    setup_packet(p, rays, hits, count);
    struct Entry {
        uint32_t ref;
        int mask;
        F t_entry;
    };
    Entry stack[(W - 1) * 136 + 2];
    int sp = 0;
    uint32_t ref = 0;
    int active = p.valid;
    const F scale = R::set1(kSlabFarScale);
    for (;;) {
        if (!(ref & kWideLeafBit)) {
            const WideNode<W>& n = nodes[ref];
            struct Child {
                float key;
                int l, mask;
                F t_entry;
            } hit[W];
            int count_hit = 0;
            for (int lanes = int(n.pad[0]); lanes; lanes &= lanes - 1) {
                const int l = __builtin_ctz(unsigned(lanes));
                F t_entry;
                const int m = packet_box(n, l, p, active, t_entry);
                if (!m) continue;
                alignas(64) float te[R::W];
                R::store(te, t_entry);
                hit[count_hit++] = {te[__builtin_ctz(unsigned(m))], l, m, t_entry};
            }
            if (count_hit > 0) {
                // Nearest (by the first hit ray's entry) on top.
                for (int i = 1; i < count_hit; ++i)
                    for (int k = i; k > 0 && hit[k - 1].key < hit[k].key; --k) {
                        const Child c = hit[k];
                        hit[k] = hit[k - 1];
                        hit[k - 1] = c;
                    }
                for (int i = 0; i < count_hit - 1; ++i)
                    stack[sp++] = {n.child[hit[i].l], hit[i].mask, hit[i].t_entry};
                ref = n.child[hit[count_hit - 1].l];
                active = hit[count_hit - 1].mask;
                continue;
            }
        } else {
            const uint32_t first = ref & kWideFirstMask;
            const uint32_t last = first + ((ref & ~kWideLeafBit) >> kWideCountShift) + 1;
            for (uint32_t k = first; k < last; ++k)
                for (int j = 0; j < W; ++j)
                    if (blocks[k].prim[j] != kWideEmpty)
                        packet_triangle<W, R>(blocks[k], j, p, active, view);
        }
        bool found = false;
        while (sp > 0) {
            const Entry e = stack[--sp];
            const int m = e.mask & R::mask(R::le(e.t_entry, R::mul(R::load(p.t), scale)));
            if (m) {
                ref = e.ref;
                active = m;
                found = true;
                break;
            }
        }
        if (!found) break;
    }
    for (int i = 0; i < count; ++i) hits[i] = {p.t[i], p.u[i], p.v[i], p.prim[i]};
}

}  // namespace
}  // namespace accelscope::simd
