#pragma once
// Compiling a GLSL compute program from a common part and a kernel (the GPU tracer's kernels,
// the GPU builders' passes): "#version 450", the defines, the common part numbered from line 1
// and the kernel from kKernelLine on, so a compiler log's line numbers are turned into the
// files' names and lines ("render/shaders/lbvh.glsl:12: error ...").
#include <string>

namespace accelscope {

constexpr int kKernelLine = 100001;

// The program id, or 0 and `error` ("compile error:\n" or "link error:\n" and the log with file
// names). Needs a current context with compute shaders.
unsigned compile_compute(const std::string& defines, const std::string& common,
                         const char* common_file, const std::string& kernel,
                         const char* kernel_file, std::string& error);

}  // namespace accelscope
