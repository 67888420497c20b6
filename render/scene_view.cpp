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

SceneView::~SceneView() {
    if (cache_fbo_) glDeleteFramebuffers(1, &cache_fbo_);
    if (cache_color_) glDeleteRenderbuffers(1, &cache_color_);
    if (cache_depth_) glDeleteRenderbuffers(1, &cache_depth_);
    if (frame_fbo_) glDeleteFramebuffers(1, &frame_fbo_);
    if (frame_color_) glDeleteRenderbuffers(1, &frame_color_);
}

// Clear and mesh into the bound framebuffer.
void SceneView::draw_mesh_pass(uint32_t width, uint32_t height, const ViewSettings& s,
                               bool lod) const {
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
    if (s.show_mesh)
        mesh_.draw(camera_.view(), camera_.projection(float(width) / float(height)), s.wireframe,
                   s.smooth, lod);
    ++mesh_passes_;
    lod_passes_ += lod;
}

bool SceneView::refresh_cache(const CacheKey& key) const {
    if (key.depth_format == 0) return false;  // the frame has no depth buffer a blit could fill
    if (cache_fbo_ && key.width == cache_key_.width && key.height == cache_key_.height &&
        key.depth_format == cache_key_.depth_format) {
        return true;
    }
    if (cache_fbo_) glDeleteFramebuffers(1, &cache_fbo_);
    if (cache_color_) glDeleteRenderbuffers(1, &cache_color_);
    if (cache_depth_) glDeleteRenderbuffers(1, &cache_depth_);
    if (frame_fbo_) glDeleteFramebuffers(1, &frame_fbo_);
    if (frame_color_) glDeleteRenderbuffers(1, &frame_color_);
    frame_valid_ = false;
    glCreateFramebuffers(1, &frame_fbo_);
    glCreateRenderbuffers(1, &frame_color_);
    glNamedRenderbufferStorage(frame_color_, GL_RGBA8, GLsizei(key.width), GLsizei(key.height));
    glNamedFramebufferRenderbuffer(frame_fbo_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, frame_color_);
    glCreateFramebuffers(1, &cache_fbo_);
    glCreateRenderbuffers(1, &cache_color_);
    glCreateRenderbuffers(1, &cache_depth_);
    glNamedRenderbufferStorage(cache_color_, GL_RGBA8, GLsizei(key.width), GLsizei(key.height));
    glNamedRenderbufferStorage(cache_depth_, GLenum(key.depth_format), GLsizei(key.width),
                               GLsizei(key.height));
    glNamedFramebufferRenderbuffer(cache_fbo_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, cache_color_);
    const GLenum attach =
        key.depth_format == GL_DEPTH24_STENCIL8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
    glNamedFramebufferRenderbuffer(cache_fbo_, attach, GL_RENDERBUFFER, cache_depth_);
    cache_key_ = CacheKey{};  // contents undefined until the next mesh pass
    if (glCheckNamedFramebufferStatus(cache_fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        glDeleteFramebuffers(1, &cache_fbo_);
        cache_fbo_ = 0;
        return false;
    }
    return true;
}

namespace {
// The depth format of the bound draw framebuffer, so a depth blit from the cache matches it
// exactly (blits need identical depth formats); 0 when it has no depth buffer.
int draw_framebuffer_depth_format() {
    GLint fbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
    GLint depth_bits = 0, stencil_bits = 0;
    const GLenum depth_att = fbo ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
    const GLenum stencil_att = fbo ? GL_STENCIL_ATTACHMENT : GL_STENCIL;
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLES, &samples);
    if (samples > 0) return 0;  // a multisampled frame cannot take a single-sampled depth blit
    GLint type = GL_NONE;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth_att,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type == GL_NONE) return 0;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth_att,
                                          GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth_bits);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, stencil_att,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type != GL_NONE)
        glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, stencil_att,
                                              GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE,
                                              &stencil_bits);
    if (depth_bits == 24 && stencil_bits == 8) return GL_DEPTH24_STENCIL8;
    if (depth_bits == 24 && stencil_bits == 0) return GL_DEPTH_COMPONENT24;
    return 0;
}
}  // namespace

void SceneView::draw(uint32_t width, uint32_t height, const ViewSettings& s) const {
    if (width == 0 || height == 0) return;  // a minimised window
    const float aspect = float(width) / float(height);
    const glm::mat4 view = camera_.view();
    const glm::mat4 proj = camera_.projection(aspect);
    // A camera that moved since the last frame: the level of detail keeps the frame rate.
    // (The first frame has no previous one: it is drawn in full.)
    const bool moving = have_last_ && (view != last_view_ || proj != last_proj_);
    have_last_ = true;
    last_view_ = view;
    last_proj_ = proj;
    const bool lod = s.lod_while_moving && moving && mesh_.has_lod();
    const size_t max_boxes = s.lod_while_moving && moving ? ViewSettings::kMovingBoxes : ~size_t(0);
    bool drawn = false;
    if (cache_on_) {
        CacheKey key{view,
                     proj,
                     width,
                     height,
                     s.show_mesh,
                     s.wireframe,
                     s.smooth,
                     lod,
                     s.background,
                     mesh_.generation(),
                     draw_framebuffer_depth_format()};
        GLint target = 0;
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
        if (refresh_cache(key)) {
            if (!(key == cache_key_)) {
                glBindFramebuffer(GL_DRAW_FRAMEBUFFER, cache_fbo_);
                draw_mesh_pass(width, height, s, lod);
                cache_key_ = key;
                frame_valid_ = false;
                glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target));
            }
            glDisable(GL_SCISSOR_TEST);  // blits are scissored
            const bool frame_hit = frame_valid_ && frame_show_boxes_ == s.show_boxes &&
                                   frame_boxes_generation_ == boxes_.generation();
            // Depth always comes from the mesh pass; colour from the boxes-over-mesh image when
            // valid.
            glBlitNamedFramebuffer(
                cache_fbo_, GLuint(target), 0, 0, GLint(width), GLint(height), 0, 0, GLint(width),
                GLint(height),
                frame_hit ? GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                GL_NEAREST);
            if (frame_hit) {
                glBlitNamedFramebuffer(frame_fbo_, GLuint(target), 0, 0, GLint(width),
                                       GLint(height), 0, 0, GLint(width), GLint(height),
                                       GL_COLOR_BUFFER_BIT, GL_NEAREST);
                return;
            }
            drawn = true;
        }
    }
    if (!drawn) draw_mesh_pass(width, height, s, lod);
    glViewport(0, 0, GLsizei(width), GLsizei(height));
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (s.show_boxes) {
        boxes_.draw(proj * view, max_boxes);
        ++box_passes_;
    }
    glDisable(GL_DEPTH_TEST);
    // A frame with only part of the boxes (a moving camera) is not kept: the next still frame
    // draws them all.
    if (cache_on_ && drawn && frame_fbo_ &&
        (!s.show_boxes || max_boxes >= boxes_.instance_count())) {
        // Keep this frame's 3D view for the next frames while nothing changes.
        GLint target = 0;
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
        glBlitNamedFramebuffer(GLuint(target), frame_fbo_, 0, 0, GLint(width), GLint(height), 0, 0,
                               GLint(width), GLint(height), GL_COLOR_BUFFER_BIT, GL_NEAREST);
        frame_valid_ = true;
        frame_show_boxes_ = s.show_boxes;
        frame_boxes_generation_ = boxes_.generation();
    }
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
