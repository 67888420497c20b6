// The contexts and the KHR_debug counter itself: a render test's "0 GL errors" only means something
// if the counter does count errors.
#include "gl_test_context.h"
#include "render/gl.h"
#include "render/readback.h"

using namespace accelscope;

using GlContextTest = test::GlTest;

TEST_F(GlContextTest, HeadlessContextIsCore43OrLater) {
    GLint major = 0, minor = 0, mask = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_GE(major * 10 + minor, 43) << current_gl_version();
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_EQ(debug().errors(), 0u);
}

TEST_F(GlContextTest, DebugCounterCountsErrors) {
    glEnable(0xBEEF);  // not a capability: GL_INVALID_ENUM
    EXPECT_EQ(debug().errors(), 1u);
    ASSERT_EQ(debug().messages().size(), 1u);
    debug().reset();
    EXPECT_EQ(debug().errors(), 0u);
}

TEST_F(GlContextTest, ReadbackIsTopRowFirst) {
    auto target = make_target(8, 6);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    // Red into GL's bottom row (y = 0 in GL) only: it must come back as the image's last row.
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 8, 1);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    const Image img = read_framebuffer(8, 6);
    EXPECT_EQ(img.at(3, 5), (Rgba8{255, 0, 0, 255}));
    EXPECT_EQ(img.at(3, 0), (Rgba8{0, 0, 255, 255}));
    EXPECT_EQ(debug().errors(), 0u);
}
