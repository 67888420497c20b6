#include "core/render/render_settings.h"

namespace accelscope {

std::string validate(const RenderSettings& s) {
    auto range = [](const char* name, uint32_t v, uint32_t lo, uint32_t hi) {
        return std::string(name) + " = " + std::to_string(v) + " is out of range [" +
               std::to_string(lo) + ", " + std::to_string(hi) + "]";
    };
    if (s.width < 1 || s.width > RenderSettings::kMaxSize)
        return range("width", s.width, 1, RenderSettings::kMaxSize);
    if (s.height < 1 || s.height > RenderSettings::kMaxSize)
        return range("height", s.height, 1, RenderSettings::kMaxSize);
    if (s.tile < 1 || s.tile > RenderSettings::kMaxTile)
        return range("tile", s.tile, 1, RenderSettings::kMaxTile);
    if (!(s.camera.vfov_degrees > 0.0f && s.camera.vfov_degrees < 180.0f))
        return "camera vertical field of view = " + std::to_string(s.camera.vfov_degrees) +
               " degrees is out of range (0, 180)";
    if (s.camera.eye == s.camera.target) return "camera eye and target coincide";
    return {};
}

bool same_image(const RenderSettings& a, const RenderSettings& b) {
    const Camera &ca = a.camera, &cb = b.camera;
    return a.mode == b.mode && a.width == b.width && a.height == b.height && ca.eye == cb.eye &&
           ca.target == cb.target && ca.up == cb.up && ca.vfov_degrees == cb.vfov_degrees &&
           a.tile == b.tile && a.heatmap_max == b.heatmap_max && a.legend == b.legend &&
           a.traversal == b.traversal;
}

}  // namespace accelscope
