#pragma once
// The View panel's Embree tracers: Embree 3 traces the session's scene for the ray-traced view,
// with rtcIntersect1 per pixel ("embree") or rtcIntersect8 per 8 pixels of a tile row ("embree8"),
// so our kernels and Embree's can be compared on the same camera, mode and image. The Embree
// scene (app/cli/embree_reference.h, quality MEDIUM) is built once, the first time one is chosen.
#include <memory>
#include <string>
#include <vector>

#include "app/cli/embree_reference.h"
#include "core/render/renderer.h"
#include "core/scene/scene.h"

namespace accelscope {

class EmbreeTracers {
  public:
    explicit EmbreeTracers(const Scene& scene) : scene_(scene) {}

    // The names offered: none in a build without Embree; "embree8" only where the CPU has AVX2
    // (EmbreeReference::packets8_supported).
    static std::vector<std::string> names();
    static bool is_name(const std::string& name);
    // Why `name` cannot trace here ("" when it can): not an Embree tracer, no Embree, no AVX2.
    static std::string unavailable(const std::string& name);

    // The tracer of that name; the first call builds the Embree scene (build_seconds()). nullptr
    // and error set when it cannot (unavailable(), or Embree failed).
    std::shared_ptr<const ExternalTracer> get(const std::string& name, std::string& error);
    bool built() const { return ref_ != nullptr; }
    double build_seconds() const { return ref_ ? ref_->build_seconds() : 0.0; }

  private:
    const Scene& scene_;
    std::shared_ptr<const EmbreeReference> ref_;
    std::shared_ptr<const ExternalTracer> single_, packets8_;
};

}  // namespace accelscope
