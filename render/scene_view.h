#pragma once
// One frame of the 3D view: clear, mesh, node boxes, in one place so the explorer window, headless
// runs and tests draw exactly the same thing.
#include "render/box_overlay.h"
#include "render/mesh_renderer.h"
#include "render/orbit_camera.h"

#include <cstdint>
#include <string>

namespace accelscope {

struct ViewSettings {
    bool wireframe = false;
    bool show_mesh = true;
    bool show_boxes = true;
    glm::vec3 background{0.13f, 0.14f, 0.17f};
};

class SceneView {
  public:
    std::string init();  // compiles the shaders: needs a current context

    MeshRenderer& mesh() { return mesh_; }
    BoxOverlay& boxes() { return boxes_; }
    OrbitCamera& camera() { return camera_; }
    const OrbitCamera& camera() const { return camera_; }

    // Draws into the bound framebuffer's (0, 0, width, height).
    void draw(uint32_t width, uint32_t height, const ViewSettings& settings) const;
    // Draws the node boxes (when shown) over what the framebuffer holds, e.g. a ray-traced image:
    // the mesh goes into the depth buffer only, so it hides the boxes behind it as in draw().
    void draw_boxes_over(uint32_t width, uint32_t height, const ViewSettings& settings) const;
    // The view-projection the last draw of a width x height frame uses (tests project boxes).
    glm::mat4 view_projection(uint32_t width, uint32_t height) const;

  private:
    MeshRenderer mesh_;
    BoxOverlay boxes_;
    OrbitCamera camera_;
};

}  // namespace accelscope
