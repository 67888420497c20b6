#include "core/render/camera.h"

#include <cmath>

namespace accelscope {

Camera Camera::benchmark(const Aabb& b) {
    Camera c;
    c.target = b.center();
    c.eye = c.target + (b.max - b.min);
    if (c.eye == c.target) c.eye = c.target + glm::vec3(1.0f);  // a point-sized scene
    const glm::vec3 view = glm::normalize(c.target - c.eye);
    // Up must not be parallel to the view direction.
    c.up = std::abs(glm::dot(view, glm::vec3(0, 1, 0))) > 0.999f ? glm::vec3(0, 0, 1)
                                                                 : glm::vec3(0, 1, 0);
    return c;
}

Ray Camera::primary_ray(uint32_t x, uint32_t y, uint32_t width, uint32_t height) const {
    return CameraRays(*this, width, height)(x, y);
}

CameraRays::CameraRays(const Camera& c, uint32_t width, uint32_t height)
    : eye_(c.eye),
      forward_(glm::normalize(c.target - c.eye)),
      right_(glm::normalize(glm::cross(forward_, c.up))),
      up_(glm::cross(right_, forward_)),
      sx_(float(width) / float(height) * std::tan(glm::radians(c.vfov_degrees) * 0.5f)),
      sy_(std::tan(glm::radians(c.vfov_degrees) * 0.5f)),
      inv_w_(1.0f / float(width)),
      inv_h_(1.0f / float(height)) {}

Ray CameraRays::operator()(uint32_t x, uint32_t y) const {
    const float px = (2.0f * (float(x) + 0.5f) * inv_w_ - 1.0f) * sx_;
    const float py = (1.0f - 2.0f * (float(y) + 0.5f) * inv_h_) * sy_;
    Ray r;
    r.origin = eye_;
    r.dir = glm::normalize(forward_ + px * right_ + py * up_);
    r.tmin = 0.0f;
    return r;
}

}  // namespace accelscope
