#pragma once
// An EGL surfaceless context with an offscreen target and a KHR_debug error counter, shared by the
// render tests. Tests skip (with the reason) where EGL surfaceless is unavailable, so CI machines
// without Mesa's EGL stay green.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "render/gl_context.h"
#include "render/gl_debug.h"
#include "render/offscreen_target.h"
#include "render/readback.h"
#include "render/scene_view.h"

namespace accelscope::test {

class GlTest : public ::testing::Test {
  protected:
    void SetUp() override {
        std::string error;
        context_ = HeadlessContext::create(GlContextOptions{}, error);
        if (!context_) GTEST_SKIP() << "EGL surfaceless context unavailable: " << error;
        debug_ = std::make_unique<GlDebugCounter>();
    }
    void TearDown() override {
        debug_.reset();
        context_.reset();
    }
    // A target of w x h, bound.
    std::unique_ptr<OffscreenTarget> make_target(uint32_t w, uint32_t h) {
        auto t = std::make_unique<OffscreenTarget>();
        EXPECT_EQ(t->resize(w, h), "");
        t->bind();
        return t;
    }
    GlDebugCounter& debug() { return *debug_; }

  private:
    std::unique_ptr<HeadlessContext> context_;
    std::unique_ptr<GlDebugCounter> debug_;
};

// A GL test with a SceneView drawing `scene` into a w x h offscreen target, camera reset to the
// scene. Call open_view() from SetUp() after GlTest::SetUp() (and the skip check).
class SceneViewGlTest : public GlTest {
  protected:
    void open_view(uint32_t w, uint32_t h, const Scene& scene) {
        target_ = make_target(w, h);
        view_ = std::make_unique<SceneView>();
        ASSERT_EQ(view_->init(), "");
        view_->mesh().upload(scene);
        view_->camera().reset(scene.bounds);
    }
    void TearDown() override {
        // GL objects go before the context does.
        view_.reset();
        target_.reset();
        GlTest::TearDown();
    }
    std::unique_ptr<OffscreenTarget> target_;
    std::unique_ptr<SceneView> view_;
};

}  // namespace accelscope::test
