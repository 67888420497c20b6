#pragma once
// Compiling a GLSL compute program from numbered parts (the GPU tracer's common part and kernels,
// the task pool and its applications, the GPU builders' passes): "#version 450", the defines,
// then part k numbered from line k * kKernelLine + 1, so a compiler log's line numbers are turned
// into the files' names and lines ("render/shaders/gpu_lbvh.glsl:12: error ...").
#include <initializer_list>
#include <string>

namespace accelscope {

constexpr int kKernelLine = 100001;  // where the second part's line numbers start

struct ShaderPart {
    const char* file;  // its name in error messages
    std::string source;
};

// The program id, or 0 and `error` ("compile error:\n" or "link error:\n" and the log with file
// names). Needs a current context with compute shaders.
unsigned compile_compute(const std::string& defines, std::initializer_list<ShaderPart> parts,
                         std::string& error);
// Two parts: a common part and a kernel.
unsigned compile_compute(const std::string& defines, const std::string& common,
                         const char* common_file, const std::string& kernel,
                         const char* kernel_file, std::string& error);

}  // namespace accelscope
