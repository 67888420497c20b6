#pragma once
// The one way project code includes OpenGL: libepoxy is the loader (it resolves GL entry points for
// GLX and EGL contexts alike, with no init call), and it must come before any other GL header.
#include <epoxy/gl.h>
