#include "render/gl_debug.h"

#include "render/gl.h"

namespace accelscope {

namespace {

void GLAPIENTRY debug_callback(GLenum, GLenum type, GLuint, GLenum, GLsizei, const GLchar* message,
                               const void* user) {
    static_cast<GlDebugCounter*>(const_cast<void*>(user))->on_message(type, message);
}

}  // namespace

GlDebugCounter::GlDebugCounter() {
    glEnable(GL_DEBUG_OUTPUT);
    // Synchronous: the callback runs inside the failing call, so a count read right after a draw
    // includes that draw's errors.
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(debug_callback, this);
}

GlDebugCounter::~GlDebugCounter() { glDebugMessageCallback(nullptr, nullptr); }

void GlDebugCounter::on_message(unsigned type, const char* message) {
    if (type != GL_DEBUG_TYPE_ERROR) return;
    ++errors_;
    if (messages_.size() < kKeptMessages) messages_.emplace_back(message ? message : "");
}

}  // namespace accelscope
