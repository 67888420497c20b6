#include "render/scene_view.h"

#include "render/gl.h"

namespace accelscope {

std::string SceneView::init() {
    if (std::string err = mesh_.init(); !err.empty()) return err;
    return boxes_.init();
}

glm::mat4 SceneView::view_projection(uint32_t width, uint32_t height) const {
    const float aspect = height ? float(width) / float(height) : 1.0f;
    return camera_.projection(aspect) * camera_.view();
}

void SceneView::draw(uint32_t width, uint32_t height, const ViewSettings& s) const {
    if (width == 0 || height == 0) return;  // a minimised window
    glViewport(0, 0, GLsizei(width), GLsizei(height));
    glClearColor(s.background.r, s.background.g, s.background.b, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // ImGui leaves blending and scissoring on and depth testing off; set what this pass needs.
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);  // the scenes are not consistently wound: shade both sides
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const float aspect = float(width) / float(height);
    const glm::mat4 view = camera_.view();
    const glm::mat4 proj = camera_.projection(aspect);
    if (s.show_mesh) mesh_.draw(view, proj, s.wireframe);
    if (s.show_boxes) boxes_.draw(proj * view);
    glDisable(GL_DEPTH_TEST);
}

void SceneView::draw_boxes_over(uint32_t width, uint32_t height, const ViewSettings& s) const {
    if (width == 0 || height == 0 || !s.show_boxes) return;
    glViewport(0, 0, GLsizei(width), GLsizei(height));
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const glm::mat4 view = camera_.view();
    const glm::mat4 proj = camera_.projection(float(width) / float(height));
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    mesh_.draw(view, proj, false);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    boxes_.draw(proj * view);
    glDisable(GL_DEPTH_TEST);
}

}  // namespace accelscope
