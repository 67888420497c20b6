#pragma once
// The batched brute-force reference: the same answers as brute_force_closest (core/brute_force.h)
// ray by ray, bit for bit, but fast enough to check big scenes against 100k rays in CI.
#include <vector>

#include "core/scene/scene.h"

namespace accelscope {

// hits[i] is exactly what brute_force_closest(scene, rays[i], h) leaves in a fresh Hit h when it
// finds a hit (same prim, t, u, v); a miss is Hit{}. Parallel over rays (oneTBB).
void brute_force_closest_batch(const Scene& scene, const std::vector<Ray>& rays,
                               std::vector<Hit>& hits);

namespace detail {
// Which SIMD kernel to use; tests force each one so the path the CI machine does not pick by
// itself is covered too. Avx2 falls back to Sse2 on a CPU without AVX2.
enum class BruteForceIsa { Auto, Sse2, Avx2 };
void brute_force_closest_batch(const Scene& scene, const std::vector<Ray>& rays,
                               std::vector<Hit>& hits, BruteForceIsa isa);
// Whether Avx2 actually runs on this CPU.
bool brute_force_has_avx2();
}  // namespace detail

}  // namespace accelscope
