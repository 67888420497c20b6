#include "core/render/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace accelscope {

namespace {
constexpr float kRadiansPerPixel = 0.005f;
constexpr float kZoomPerStep = 0.9f;
// Keep the view direction this far (radians) from the up axis: lookAt degenerates on it.
constexpr float kPoleMargin = 0.01f;
}  // namespace

void OrbitCamera::reset(const Aabb& scene_bounds) {
    bounds_ = scene_bounds.is_empty() ? Aabb{glm::vec3(0.0f), glm::vec3(1.0f)} : scene_bounds;
    camera_ = Camera::benchmark(bounds_);
}

void OrbitCamera::orbit(float dx, float dy) {
    orbit_radians(-dx * kRadiansPerPixel, dy * kRadiansPerPixel);
}

void OrbitCamera::orbit_radians(float yaw, float pitch) {
    const glm::vec3 up = glm::normalize(camera_.up);
    glm::vec3 offset = camera_.eye - camera_.target;
    const float dist = glm::length(offset);
    if (dist <= 0.0f) return;
    // Yaw about the world up axis through the target.
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), yaw, up) * glm::vec4(offset, 0.0f));
    // Pitch about the camera's right axis, clamped short of the poles.
    const float polar = std::acos(std::clamp(glm::dot(offset / dist, up), -1.0f, 1.0f));
    const float new_polar = std::clamp(polar - pitch, kPoleMargin, float(M_PI) - kPoleMargin);
    const glm::vec3 right = glm::normalize(glm::cross(-offset, up));
    offset =
        glm::vec3(glm::rotate(glm::mat4(1.0f), polar - new_polar, right) * glm::vec4(offset, 0.0f));
    camera_.eye = camera_.target + offset;
}

void OrbitCamera::pan(float dx, float dy, float viewport_height) {
    const glm::vec3 forward = glm::normalize(camera_.target - camera_.eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera_.up));
    const glm::vec3 up = glm::cross(right, forward);
    // World units per pixel at the target's distance, so the point under the cursor follows it.
    const float dist = glm::length(camera_.target - camera_.eye);
    const float scale = 2.0f * dist * std::tan(glm::radians(camera_.vfov_degrees) * 0.5f) /
                        std::max(viewport_height, 1.0f);
    const glm::vec3 move = (-dx * right + dy * up) * scale;
    camera_.eye += move;
    camera_.target += move;
}

void OrbitCamera::zoom(float steps) {
    const glm::vec3 offset = camera_.eye - camera_.target;
    camera_.eye = camera_.target + offset * std::pow(kZoomPerStep, steps);
}

void OrbitCamera::frame(const Aabb& box, float aspect) {
    if (box.is_empty()) return;
    const float radius = std::max(0.5f * glm::length(box.extent()), 1e-6f);
    glm::vec3 dir = camera_.eye - camera_.target;
    if (glm::length(dir) <= 0.0f) dir = glm::vec3(0, 0, 1);
    dir = glm::normalize(dir);
    // The narrower of the vertical and horizontal half angles decides.
    const float half_v = glm::radians(camera_.vfov_degrees) * 0.5f;
    const float half_h = std::atan(std::tan(half_v) * std::max(aspect, 1e-3f));
    const float dist = radius / std::sin(std::min(half_v, half_h));
    camera_.target = box.center();
    camera_.eye = camera_.target + dir * dist;
}

float OrbitCamera::fly_speed() const { return 0.5f * glm::length(bounds_.extent()); }

void OrbitCamera::fly(const glm::vec3& move, float seconds) {
    const glm::vec3 forward = glm::normalize(camera_.target - camera_.eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera_.up));
    const glm::vec3 up = glm::normalize(camera_.up);
    const glm::vec3 step =
        (move.x * right + move.y * up + move.z * forward) * (fly_speed() * seconds);
    camera_.eye += step;
    camera_.target += step;
}

void OrbitCamera::look(float dx, float dy) {
    const glm::vec3 up = glm::normalize(camera_.up);
    glm::vec3 offset = camera_.target - camera_.eye;
    const float dist = glm::length(offset);
    if (dist <= 0.0f) return;
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), -dx * kRadiansPerPixel, up) *
                       glm::vec4(offset, 0.0f));
    const float polar = std::acos(std::clamp(glm::dot(offset / dist, up), -1.0f, 1.0f));
    const float new_polar =
        std::clamp(polar + dy * kRadiansPerPixel, kPoleMargin, float(M_PI) - kPoleMargin);
    const glm::vec3 right = glm::normalize(glm::cross(offset, up));
    offset =
        glm::vec3(glm::rotate(glm::mat4(1.0f), polar - new_polar, right) * glm::vec4(offset, 0.0f));
    camera_.target = camera_.eye + offset;
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(camera_.eye, camera_.target, camera_.up); }

glm::mat4 OrbitCamera::projection(float aspect) const {
    // Fit near/far to the bounding sphere: the benchmark eye sits at 2 radii from the centre, so
    // the depth range is [~1, 3] radii and 24-bit depth separates the mesh from the box lines.
    const float radius = 0.5f * glm::length(bounds_.extent()) * 1.01f + 1e-6f;
    const float d = glm::length(camera_.eye - bounds_.center());
    const float far_plane = d + radius;
    const float near_plane = std::max(far_plane * 1e-4f, d - radius);
    return glm::perspective(glm::radians(camera_.vfov_degrees), aspect, near_plane, far_plane);
}

}  // namespace accelscope
