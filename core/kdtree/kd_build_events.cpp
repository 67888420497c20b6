#include "core/kdtree/kd_build_events.h"

#include <algorithm>
#include <bit>
#include <vector>

namespace accelscope::kd_detail {

void sweep_axis(const KdEvent* ev, size_t n_ev, uint32_t n_prims, int axis, const Aabb& v,
                const KdBuildParams& p, KdSplit& best) {
    const glm::vec3 e = v.extent();
    const double ea = e[(axis + 1) % 3], eb = e[(axis + 2) % 3];
    const double cap = ea * eb, side = ea + eb;
    const double sa_v = 2.0 * (cap + side * e[axis]);
    if (!(sa_v > 0.0)) return;
    const double inv_sa = 1.0 / sa_v;
    const double k0 = 2.0 * cap * inv_sa, k1 = 2.0 * side * inv_sa;  // SA(child)/SA(V) = k0 + k1*d
    const double kt = p.cost.kt, ki = p.cost.ki, bonus = 1.0 - p.empty_bonus;
    const double vmin = v.min[axis], vmax = v.max[axis];
    const float fmin = v.min[axis], fmax = v.max[axis];
    uint32_t nl = 0, nr = n_prims;
    size_t i = 0;
    while (i < n_ev) {
        const float pos = ev[i].pos;
        uint32_t c[3] = {0, 0, 0};  // end, planar, start events at this position
        do {
            ++c[ev[i].type()];
            ++i;
        } while (i < n_ev && ev[i].pos == pos);
        const uint32_t n_end = c[kEnd], n_planar = c[kPlanar], n_start = c[kStart];
        // Wald & Havran Alg. 3: at this plane, N_P = planar, N_R loses those ending or lying here.
        nr -= n_planar + n_end;
        if (pos > fmin && pos < fmax) {
            const double pl = k0 + k1 * (double(pos) - vmin);
            const double pr = k0 + k1 * (vmax - double(pos));
            auto cost = [&](uint32_t l, uint32_t r) {
                const double c = kt + ki * (pl * l + pr * r);
                return (l == 0 || r == 0) ? c * bonus : c;
            };
            const double cl = cost(nl + n_planar, nr);
            const double cr = n_planar ? cost(nl, nr + n_planar) : cl;
            const bool left = cl <= cr;
            const double cmin = left ? cl : cr;
            if (best.axis < 0 || cmin < best.cost) best = KdSplit{axis, pos, left, cmin};
        }
        nl += n_start + n_planar;
    }
}

void sort_events(KdEvent* begin, KdEvent* end) {
    const size_t n = size_t(end - begin);
    if (n < 4096) {
        std::sort(begin, end);
        return;
    }
    // Float bits -> unsigned order (negative: flip all bits; positive: flip the sign bit), so the
    // 64-bit value (position << 32 | key) orders exactly like operator<. LSD, 16-bit digits.
    std::vector<uint64_t> a(n), b(n);
    for (size_t i = 0; i < n; ++i) {
        uint32_t u = std::bit_cast<uint32_t>(begin[i].pos);
        u ^= (u >> 31) ? 0xffffffffu : 0x80000000u;
        a[i] = uint64_t(u) << 32 | begin[i].key;
    }
    std::vector<size_t> count(1u << 16);
    for (int pass = 0; pass < 4; ++pass) {
        const int shift = 16 * pass;
        std::fill(count.begin(), count.end(), 0);
        for (size_t i = 0; i < n; ++i) ++count[(a[i] >> shift) & 0xffffu];
        size_t sum = 0;
        for (size_t& c : count) {
            const size_t t = c;
            c = sum;
            sum += t;
        }
        for (size_t i = 0; i < n; ++i) b[count[(a[i] >> shift) & 0xffffu]++] = a[i];
        a.swap(b);
    }
    for (size_t i = 0; i < n; ++i) {
        uint32_t u = uint32_t(a[i] >> 32);
        u ^= (u >> 31) ? 0x80000000u : 0xffffffffu;
        begin[i] = KdEvent{std::bit_cast<float>(u), uint32_t(a[i])};
    }
}

void classify(const KdEvent* ev, size_t n_ev, const KdSplit& split, uint8_t* side) {
    for (size_t i = 0; i < n_ev; ++i) side[ev[i].prim()] = kBoth;
    const float s = split.pos;
    for (size_t i = 0; i < n_ev; ++i) {
        const KdEvent& e = ev[i];
        const uint32_t t = e.type();
        if (t == kEnd && e.pos <= s) {
            side[e.prim()] = kLeftOnly;
        } else if (t == kStart && e.pos >= s) {
            side[e.prim()] = kRightOnly;
        } else if (t == kPlanar) {
            if (e.pos < s || (e.pos == s && split.planar_left))
                side[e.prim()] = kLeftOnly;
            else
                side[e.prim()] = kRightOnly;
        }
    }
}

}  // namespace accelscope::kd_detail
