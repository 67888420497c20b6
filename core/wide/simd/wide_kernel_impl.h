#pragma once
// The single-ray wide BVH kernel, written once over a lane type V (4 or 8 floats of one ISA) and
// included only by the per-ISA files, each inside its own unnamed namespace (wide_kernels.h).
// It performs the reference traversal's tests (core/wide/wide_traverse.h) in the same order with
// the same float operations (the files are compiled with -ffp-contract=off, so no FMA changes a
// rounding), so hits and visit counts are the scalar ones.
#include <immintrin.h>

#include <cstdint>
#include <cstring>
#include <utility>

#include "core/geometry/slab_scale.h"
#include "core/wide/simd/wide_kernels.h"
#include "core/wide/wide_layout.h"
#include "core/wide/wide_order.h"

namespace accelscope::simd {
namespace {

inline uint32_t sign_bit(float x) {
    uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return b >> 31;
}

// The per-ray constants of RayBoxPrecomp and WatertightRay (core/geometry), computed alike.
struct RaySetup {
    float inv[3];
    uint32_t near_row[3], far_row[3];  // float offsets of the near/far slab rows in a node
    int kx, ky, kz;
    float sx, sy, sz;
    bool precise;  // WatertightRay::precise: every triangle goes to the scalar (double) test
};

inline bool subnormal(float x) { return x != 0.0f && __builtin_fabsf(x) < 1.17549435e-38f; }

template <int W>
inline RaySetup setup_ray(const KRay& r) {
    RaySetup s;
    for (int a = 0; a < 3; ++a) {
        s.inv[a] = 1.0f / r.d[a];
        const uint32_t neg = sign_bit(r.d[a]);
        s.near_row[a] = uint32_t((neg ? 3 + a : a) * W);
        s.far_row[a] = uint32_t((neg ? a : 3 + a) * W);
    }
    const float ax = __builtin_fabsf(r.d[0]), ay = __builtin_fabsf(r.d[1]),
                az = __builtin_fabsf(r.d[2]);
    s.kz = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
    s.kx = (s.kz + 1) % 3;
    s.ky = (s.kx + 1) % 3;
    if (r.d[s.kz] < 0.0f) {
        const int k = s.kx;
        s.kx = s.ky;
        s.ky = k;
    }
    s.sx = r.d[s.kx] / r.d[s.kz];
    s.sy = r.d[s.ky] / r.d[s.kz];
    s.sz = 1.0f / r.d[s.kz];
    s.precise = subnormal(s.sx) || subnormal(s.sy) || subnormal(s.sz);
    return s;
}

inline bool closer(float t, uint32_t prim, const KHit& best) {
    return t < best.t || (t == best.t && prim < best.prim);
}

// The slab test of all W lanes (intersect_box, core/geometry/ray.h): max_ps(a, b) is a > b ? a :
// b and min_ps(a, b) is a < b ? a : b, the scalar test's selections, NaNs included.
template <class V>
inline int test_lanes(const float* node, const RaySetup& s, const typename V::F o[3],
                      const typename V::F inv[3], float tmin, float tmax, typename V::F& t_entry) {
    using F = typename V::F;
    const F far_scale = V::set1(kSlabFarScale);
    F t0 = V::set1(tmin), t1 = V::set1(tmax);
    for (int a = 0; a < 3; ++a) {
        const F tn = V::mul(V::sub(V::load(node + s.near_row[a]), o[a]), inv[a]);
        const F tf = V::mul(V::mul(V::sub(V::load(node + s.far_row[a]), o[a]), inv[a]), far_scale);
        t0 = V::max(tn, t0);
        t1 = V::min(tf, t1);
    }
    t_entry = t0;
    return V::mask(V::le(t0, t1));
}

// Lanes of a triangle block the watertight test accepts in [tmin, tmax] (intersect_triangle,
// core/geometry/triangle.h, the same operations lane-wise); `redo` gets the lanes with an edge
// function of exactly 0, which the scalar test redoes in double.
template <class V>
struct BlockResult {
    typename V::F t, u, v;
    int hit, redo;
};

template <class V>
inline BlockResult<V> test_block(const TriBlock<V::W>& blk, const RaySetup& s, const KRay& r,
                                 float tmin, float tmax) {
    using F = typename V::F;
    constexpr int W = V::W;
    const float* vp = &blk.v[0][0][0];
    const auto at = [&](int vert, int axis) { return V::load(vp + (vert * 3 + axis) * W); };
    const F okx = V::set1(r.o[s.kx]), oky = V::set1(r.o[s.ky]), okz = V::set1(r.o[s.kz]);
    const F sx = V::set1(s.sx), sy = V::set1(s.sy), sz = V::set1(s.sz);
    const F a_kx = V::sub(at(0, s.kx), okx), a_ky = V::sub(at(0, s.ky), oky),
            a_kz = V::sub(at(0, s.kz), okz);
    const F b_kx = V::sub(at(1, s.kx), okx), b_ky = V::sub(at(1, s.ky), oky),
            b_kz = V::sub(at(1, s.kz), okz);
    const F c_kx = V::sub(at(2, s.kx), okx), c_ky = V::sub(at(2, s.ky), oky),
            c_kz = V::sub(at(2, s.kz), okz);
    const F ax = V::sub(a_kx, V::mul(sx, a_kz)), ay = V::sub(a_ky, V::mul(sy, a_kz));
    const F bx = V::sub(b_kx, V::mul(sx, b_kz)), by = V::sub(b_ky, V::mul(sy, b_kz));
    const F cx = V::sub(c_kx, V::mul(sx, c_kz)), cy = V::sub(c_ky, V::mul(sy, c_kz));
    const F u = V::sub(V::mul(cx, by), V::mul(cy, bx));
    const F v = V::sub(V::mul(ax, cy), V::mul(ay, cx));
    const F w = V::sub(V::mul(bx, ay), V::mul(by, ax));
    const F zero = V::set1(0.0f);
    const int valid = ~V::mask_eq_u32(blk.prim, kWideEmpty) & ((1 << W) - 1);
    const int redo =
        V::mask(V::or_(V::or_(V::eq(u, zero), V::eq(v, zero)), V::eq(w, zero))) & valid;
    const F neg = V::or_(V::or_(V::lt(u, zero), V::lt(v, zero)), V::lt(w, zero));
    const F pos = V::or_(V::or_(V::gt(u, zero), V::gt(v, zero)), V::gt(w, zero));
    const F det = V::add(V::add(u, v), w);
    const int rejected = V::mask(V::and_(neg, pos)) | V::mask(V::eq(det, zero));
    const F az = V::mul(sz, a_kz), bz = V::mul(sz, b_kz), cz = V::mul(sz, c_kz);
    F t_scaled = V::add(V::add(V::mul(u, az), V::mul(v, bz)), V::mul(w, cz));
    // Two-sided: where det < 0 flip both signs (a negation is exactly a sign-bit flip).
    const F flip = V::and_(V::lt(det, zero), V::set1(-0.0f));
    const F det_abs = V::xor_(det, flip);
    t_scaled = V::xor_(t_scaled, flip);
    const F tmin_v = V::set1(tmin), tmax_v = V::set1(tmax);
    const F lo = V::sub(V::mul(V::mul(tmin_v, det_abs), V::set1(1.0f - 1e-6f)), V::set1(1e-30f));
    const F hi = V::mul(V::mul(tmax_v, det_abs), V::set1(1.0f + 1e-6f));
    const F inv_det = V::div(V::set1(1.0f), det_abs);
    const F t = V::mul(t_scaled, inv_det);
    const F pass = V::and_(V::and_(V::ge(t_scaled, lo), V::le(t_scaled, hi)),
                           V::and_(V::ge(t, tmin_v), V::le(t, tmax_v)));
    BlockResult<V> res;
    res.t = t;
    res.u = V::mul(V::xor_(v, flip), inv_det);
    res.v = V::mul(V::xor_(w, flip), inv_det);
    res.hit = V::mask(pass) & valid & ~rejected & ~redo;
    res.redo = redo;
    if (s.precise) {  // the scalar test redoes every lane in double
        res.hit = 0;
        res.redo = valid;
    }
    return res;
}

// One ray's closest-hit traversal as a state that advances one node or leaf per step(), so the
// single-ray kernel runs it to the end and the stream kernel interleaves several.
template <class V>
struct ClosestRay {
    static constexpr int W = V::W;
    using F = typename V::F;
    struct Entry {
        uint32_t ref;
        float t;
    };
    RaySetup s;
    F o[3], inv[3];
    KRay ray;
    KHit hit;
    float hit_t_in;
    uint32_t prim_in, ref = 0;
    int sp = 0;
    // kStackSize<W> entries of the caller's: kept out of the struct so that the compiler can hold
    // the ray's constants in registers rather than in the memory of a 7 KiB object.
    Entry* stack = nullptr;

    void start(const KRay& r, const KHit& h) {
        ray = r;
        hit = h;
        s = setup_ray<W>(r);
        for (int a = 0; a < 3; ++a) {
            o[a] = V::set1(r.o[a]);
            inv[a] = V::set1(s.inv[a]);
        }
        if (r.tmax < hit.t) hit.t = r.tmax;
        hit_t_in = hit.t;
        prim_in = hit.prim;
        ref = 0;
        sp = 0;
    }
    bool found() const { return hit.t != hit_t_in || hit.prim != prim_in; }

    // Tests the node or leaf `ref` and moves to the next; false when the traversal is over.
    bool step(const WideView& view) {
        if (!(ref & kWideLeafBit)) {
            const WideNode<W>& n = static_cast<const WideNode<W>*>(view.nodes)[ref];
            F t_entry;
            const int m =
                test_lanes<V>(&n.bmin[0][0], s, o, inv, ray.tmin, hit.t * kSlabFarScale, t_entry) &
                int(n.pad[0]);
            if (m) {
                alignas(32) float te[W];
                V::store(te, t_entry);
                uint32_t keys[W];
                const int count = V::compact_keys(t_entry, m, keys);
                wide_order::sort(keys, count);
                for (int i = count - 1; i > 0; --i) {
                    const uint32_t l = keys[i] & (W - 1);
                    stack[sp++] = {n.child[l], te[l]};
                }
                ref = n.child[keys[0] & (W - 1)];
                return true;
            }
        } else {
            test_leaf(view);
        }
        while (sp > 0) {
            const Entry e = stack[--sp];
            if (e.t <= hit.t * kSlabFarScale) {
                ref = e.ref;
                return true;
            }
        }
        return false;
    }

    void test_leaf(const WideView& view) {
        const auto* blocks = static_cast<const TriBlock<W>*>(view.blocks);
        const uint32_t first = ref & kWideFirstMask;
        const uint32_t last = first + ((ref & ~kWideLeafBit) >> kWideCountShift) + 1;
        for (uint32_t k = first; k < last; ++k) {
            const TriBlock<W>& blk = blocks[k];
            const BlockResult<V> r = test_block<V>(blk, s, ray, ray.tmin, hit.t);
            if (r.hit) {
                alignas(32) float t[W], u[W], v[W];
                V::store(t, r.t);
                V::store(u, r.u);
                V::store(v, r.v);
                for (int m = r.hit; m; m &= m - 1) {
                    const int l = __builtin_ctz(unsigned(m));
                    if (closer(t[l], blk.prim[l], hit)) hit = {t[l], u[l], v[l], blk.prim[l]};
                }
            }
            for (int m = r.redo; m; m &= m - 1) {
                const int l = __builtin_ctz(unsigned(m));
                float tuv[3];
                if (view.fallback(view.tris, blk.prim[l], ray, ray.tmin, hit.t, tuv) &&
                    closer(tuv[0], blk.prim[l], hit))
                    hit = {tuv[0], tuv[1], tuv[2], blk.prim[l]};
            }
        }
    }
};

template <class V>
bool closest(const WideView& view, const KRay& ray, KHit& hit) {
    typename ClosestRay<V>::Entry stack[wide_order::kStackSize<V::W>];
    ClosestRay<V> r;
    r.stack = stack;
    r.start(ray, hit);
    while (r.step(view)) {
    }
    hit = r.hit;
    return r.found();
}

template <class V>
void closest_n(const WideView& view, const KRay* rays, KHit* hits, size_t n) {
    for (size_t i = 0; i < n; ++i) closest<V>(view, rays[i], hits[i]);
}

// Ray streams for incoherent rays: kInFlight independent rays advance in turn, one step each, so
// the node and triangle fetches of one overlap the arithmetic of the others (the out-of-order
// core keeps several misses outstanding); a finished ray's slot takes the next ray of the batch.
constexpr int kInFlight = kStreamRaysInFlight;

template <class V>
void closest_stream(const WideView& view, const KRay* rays, KHit* hits, size_t n) {
    typename ClosestRay<V>::Entry stacks[kInFlight][wide_order::kStackSize<V::W>];
    ClosestRay<V> slot[kInFlight];
    for (int k = 0; k < kInFlight; ++k) slot[k].stack = stacks[k];
    size_t ray_of[kInFlight];
    size_t next = 0;
    int live = 0;
    for (int k = 0; k < kInFlight && next < n; ++k, ++next, ++live) {
        slot[k].start(rays[next], hits[next]);
        ray_of[k] = next;
    }
    while (live > 0) {
        for (int k = 0; k < live;) {
            if (slot[k].step(view)) {
                ++k;
                continue;
            }
            hits[ray_of[k]] = slot[k].hit;
            if (next < n) {
                slot[k].start(rays[next], hits[next]);
                ray_of[k] = next++;
                ++k;
            } else {  // move the last live slot here (its stack goes with it)
                --live;
                if (k != live) {
                    std::swap(slot[k], slot[live]);
                    ray_of[k] = ray_of[live];
                }
            }
        }
    }
}

template <class V>
bool any(const WideView& view, const KRay& ray) {
    constexpr int W = V::W;
    using F = typename V::F;
    const auto* nodes = static_cast<const WideNode<W>*>(view.nodes);
    const auto* blocks = static_cast<const TriBlock<W>*>(view.blocks);
    const RaySetup s = setup_ray<W>(ray);
    const F o[3] = {V::set1(ray.o[0]), V::set1(ray.o[1]), V::set1(ray.o[2])};
    const F inv[3] = {V::set1(s.inv[0]), V::set1(s.inv[1]), V::set1(s.inv[2])};
    uint32_t stack[wide_order::kStackSize<W>];
    int sp = 0;
    uint32_t ref = 0;
    for (;;) {
        if (!(ref & kWideLeafBit)) {
            const WideNode<W>& n = nodes[ref];
            F t_entry;
            int m = test_lanes<V>(&n.bmin[0][0], s, o, inv, ray.tmin, ray.tmax, t_entry) &
                    int(n.pad[0]);
            if (m) {
                // The reference visits the lowest hit lane first and pushes the others, highest
                // deepest in the stack.
                const int first = __builtin_ctz(unsigned(m));
                for (int rest = m & (m - 1); rest;) {
                    const int l = 31 - __builtin_clz(unsigned(rest));
                    stack[sp++] = n.child[l];
                    rest &= ~(1 << l);
                }
                ref = n.child[first];
                continue;
            }
        } else {
            const uint32_t first = ref & kWideFirstMask;
            const uint32_t last = first + ((ref & ~kWideLeafBit) >> kWideCountShift) + 1;
            for (uint32_t k = first; k < last; ++k) {
                const TriBlock<W>& blk = blocks[k];
                const BlockResult<V> r = test_block<V>(blk, s, ray, ray.tmin, ray.tmax);
                if (r.hit) return true;
                for (int m = r.redo; m; m &= m - 1) {
                    float tuv[3];
                    if (view.fallback(view.tris, blk.prim[__builtin_ctz(unsigned(m))], ray,
                                      ray.tmin, ray.tmax, tuv))
                        return true;
                }
            }
        }
        if (sp == 0) return false;
        ref = stack[--sp];
    }
}

}  // namespace
}  // namespace accelscope::simd
