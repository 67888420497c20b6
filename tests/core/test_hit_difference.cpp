// The difference view's comparison (core/render/hit_difference.h): primitive mismatches (hit
// against miss included) and t mismatches beyond the relative epsilon are counted and coloured,
// matches are the shaded image at a third.
#include <gtest/gtest.h>

#include "core/render/hit_difference.h"

using namespace accelscope;

TEST(HitDifference, CountsAndColoursEachKindOfMismatch) {
    const Image shaded(3, 2, Rgba8{90, 120, 150, 255});
    std::vector<Hit> a(6), b(6);
    for (int i = 0; i < 6; ++i) {
        a[size_t(i)] = b[size_t(i)] = Hit{10.0f + float(i), 0.1f, 0.2f, uint32_t(i)};
    }
    b[1].prim = 7;                     // another primitive
    b[2] = Hit{};                      // a miss against a hit
    a[3].t = b[3].t * (1.0f + 4e-6f);  // t beyond 1e-6
    a[4].t = b[4].t * (1.0f + 5e-7f);  // t within it
    a[5] = b[5] = Hit{};               // both miss
    const HitDifference d = compare_hits(a, b, shaded);
    EXPECT_EQ(d.prim_mismatches, 2u);
    EXPECT_EQ(d.t_mismatches, 1u);
    const std::vector<HitMismatch> expect = {HitMismatch::None, HitMismatch::Prim,
                                             HitMismatch::Prim, HitMismatch::T,
                                             HitMismatch::None, HitMismatch::None};
    EXPECT_EQ(d.mismatch, expect);
    EXPECT_EQ(d.image.pixels[1], kPrimMismatch);
    EXPECT_EQ(d.image.pixels[3], kTMismatch);
    EXPECT_EQ(d.image.pixels[0], (Rgba8{30, 40, 50, 255}));
    EXPECT_EQ(d.image.width, 3u);
}
