#pragma once
// Embree 3 as the reference `bench --reference embree` compares against: the scene's triangles in
// one RTC_GEOMETRY_TYPE_TRIANGLE geometry (build quality MEDIUM, Embree's default), traced with
// rtcIntersect1 and optionally rtcIntersect8. Without Embree in the build, create() fails with a
// message and nothing links against Embree.
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/ray.h"
#include "core/scene/scene.h"

namespace accelscope {

// Whether this build was compiled with Embree (ACCELSCOPE_HAVE_EMBREE).
bool embree_available();

class EmbreeReference {
  public:
    // Builds the Embree scene (timed: build_seconds()). Returns nullptr and sets error when Embree
    // is missing from the build or the device/scene cannot be created.
    static std::unique_ptr<EmbreeReference> create(const Scene& scene, std::string& error);
    ~EmbreeReference();
    EmbreeReference(const EmbreeReference&) = delete;
    EmbreeReference& operator=(const EmbreeReference&) = delete;

    double build_seconds() const { return build_seconds_; }

    // Closest hit of every ray with rtcIntersect1, parallel over for_each_ray_chunk (the same
    // chunks as our traversal). hits[i].t = tfar, hits[i].prim = primID; a miss stays Hit{}.
    // Each ray is traced over [ray.tmin, inf), as our benchmark rays are.
    void trace(const std::vector<Ray>& rays, std::vector<Hit>& hits) const;

    // The same with rtcIntersect8 on packets of 8 consecutive rays (the last one masked).
    // Only call when packets8_supported().
    void trace_packets8(const std::vector<Ray>& rays, std::vector<Hit>& hits) const;

    // The same on the calling thread for rays [0, n) (the explorer's tile rows): rtcIntersect1
    // per ray, or rtcIntersect8 on consecutive groups of 8 (packets8_supported() only). hits
    // must hold Hit{} on entry; a miss leaves it.
    void closest_batch(const Ray* rays, Hit* hits, size_t n) const;
    void closest_batch8(const Ray* rays, Hit* hits, size_t n) const;

    // rtcIntersect8 is timed only where the CPU has AVX2, where Embree runs it natively.
    static bool packets8_supported();

    struct Impl;

  private:
    explicit EmbreeReference(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
    double build_seconds_ = 0.0;
};

}  // namespace accelscope
