#include "core/render/hit_difference.h"

#include <cmath>

namespace accelscope {

HitDifference compare_hits(std::span<const Hit> a, std::span<const Hit> b, const Image& shaded,
                           float t_rel_eps) {
    HitDifference d;
    d.t_rel_eps = t_rel_eps;
    d.image = Image(shaded.width, shaded.height);
    const size_t n = std::min({a.size(), b.size(), shaded.pixels.size()});
    d.mismatch.assign(n, HitMismatch::None);
    for (size_t i = 0; i < n; ++i) {
        HitMismatch m = HitMismatch::None;
        if (a[i].prim != b[i].prim)
            m = HitMismatch::Prim;
        else if (a[i].valid() && std::abs(a[i].t - b[i].t) > t_rel_eps * std::abs(b[i].t))
            m = HitMismatch::T;
        d.mismatch[i] = m;
        d.prim_mismatches += m == HitMismatch::Prim;
        d.t_mismatches += m == HitMismatch::T;
        const Rgba8 c = shaded.pixels[i];
        d.image.pixels[i] = m == HitMismatch::Prim ? kPrimMismatch
                            : m == HitMismatch::T
                                ? kTMismatch
                                : Rgba8{uint8_t(c.r / 3), uint8_t(c.g / 3), uint8_t(c.b / 3), 255};
    }
    return d;
}

}  // namespace accelscope
