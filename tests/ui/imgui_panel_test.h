#pragma once
// A GL test with an offscreen target of W x H pixels and an ImGui layer without a window (the
// panels are drawn by the test's own frames). Skips without EGL surfaceless, as GlTest does.
#include <memory>

#include "../render/gl_test_context.h"
#include "ui/imgui_layer.h"

namespace accelscope::test {

template <uint32_t W, uint32_t H>
class ImguiPanelTest : public GlTest {
  protected:
    static constexpr uint32_t kW = W, kH = H;
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped()) return;
        target_ = make_target(kW, kH);
        imgui_ = std::make_unique<ImguiLayer>(nullptr);
    }
    void TearDown() override {
        imgui_.reset();
        target_.reset();
        GlTest::TearDown();
    }

    std::unique_ptr<OffscreenTarget> target_;
    std::unique_ptr<ImguiLayer> imgui_;
};

}  // namespace accelscope::test
