#pragma once
// The difference view of the ray-traced image (issue 16): two tracers' hits of the same rays (the
// GPU's and a CPU traversal's), compared pixel by pixel on the primitive id and on t within a
// relative epsilon; mismatches are counted and drawn over the dimmed image so they stand out.
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry/ray.h"
#include "core/render/image.h"

namespace accelscope {

enum class HitMismatch : uint8_t { None, Prim, T };

struct HitDifference {
    Image image;                        // matches: `shaded` at a third; Prim: red; T: orange
    std::vector<HitMismatch> mismatch;  // per pixel, row-major
    uint64_t prim_mismatches = 0, t_mismatches = 0;
    float t_rel_eps = 0.0f;
};

inline constexpr Rgba8 kPrimMismatch{255, 40, 40, 255};
inline constexpr Rgba8 kTMismatch{255, 170, 0, 255};

// a, b and shaded.pixels have one entry per pixel. A pixel differs on Prim when the primitive ids
// differ (a hit against a miss included), on T when they agree but |t_a - t_b| > eps * |t_b|.
HitDifference compare_hits(std::span<const Hit> a, std::span<const Hit> b, const Image& shaded,
                           float t_rel_eps = 1e-6f);

}  // namespace accelscope
