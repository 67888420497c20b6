#pragma once
// The explorer's camera: a core Camera (eye, target, up, vertical fov) moved by orbit, pan and
// zoom. Its view and projection reproduce the core camera's rays exactly (glm::lookAt builds the
// same frame as CameraRays: forward, right = forward x up, up' = right x forward; glm::perspective
// the same tan(fov/2) scaling), so the raster view and the CPU ray tracer show the same picture.
#include <glm/glm.hpp>

#include "core/geometry/aabb.h"
#include "core/render/camera.h"

namespace accelscope {

class OrbitCamera {
  public:
    // Camera::benchmark(bounds); near/far planes are fitted to the bounds.
    void reset(const Aabb& scene_bounds);

    const Camera& camera() const { return camera_; }
    void set_camera(const Camera& c) { camera_ = c; }

    // Mouse motion in pixels over a viewport `height` pixels tall.
    void orbit(float dx, float dy);
    // The same turn in radians: yaw about the world up axis, pitch about the camera's right axis.
    void orbit_radians(float yaw, float pitch);
    void pan(float dx, float dy, float viewport_height);
    // Wheel steps: positive moves closer.
    void zoom(float steps);

    // Keeps the view direction and moves the eye so the sphere around `box` fits the view of a
    // viewport with this aspect (width / height) in both directions; the target becomes its centre.
    void frame(const Aabb& box, float aspect);
    // Fly mode. `move` = (right, up, forward) in units of the fly speed, over `seconds`: the speed
    // is half the scene's diagonal per second, so every scene takes about as long to cross.
    void fly(const glm::vec3& move, float seconds);
    // Mouse look: turns the view direction about the eye (the target moves, the eye stays).
    void look(float dx, float dy);
    float fly_speed() const;  // world units per second

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;

  private:
    Camera camera_;
    Aabb bounds_{glm::vec3(0.0f), glm::vec3(1.0f)};
};

}  // namespace accelscope
