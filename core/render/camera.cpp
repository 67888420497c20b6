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
    const glm::vec3 forward = glm::normalize(target - eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, up));
    const glm::vec3 cam_up = glm::cross(right, forward);
    const float tan_half = std::tan(glm::radians(vfov_degrees) * 0.5f);
    const float aspect = float(width) / float(height);
    const float px = (2.0f * (float(x) + 0.5f) / float(width) - 1.0f) * aspect * tan_half;
    const float py = (1.0f - 2.0f * (float(y) + 0.5f) / float(height)) * tan_half;
    Ray r;
    r.origin = eye;
    r.dir = glm::normalize(forward + px * right + py * cam_up);
    r.tmin = 0.0f;
    return r;
}

}  // namespace accelscope
