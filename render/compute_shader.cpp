#include "render/compute_shader.h"

#include <algorithm>
#include <regex>

#include "render/gl.h"

namespace accelscope {

namespace {

// "0:12(5): error" (Mesa) or "0(12) : error" (NVIDIA) with the file and its line.
std::string with_file_names(const std::string& log, const char* common_file,
                            const char* kernel_file) {
    static const std::regex where(R"((^|\n)[0-9]+[:(]([0-9]+)\)?)");
    std::string out;
    size_t last = 0;
    for (std::sregex_iterator it(log.begin(), log.end(), where), end; it != end; ++it) {
        const std::smatch& m = *it;
        out += log.substr(last, size_t(m.position(0)) - last);
        const int line = std::stoi(m[2].str());
        out += m[1].str() + (line >= kKernelLine ? std::string(kernel_file) + ":" +
                                                       std::to_string(line - kKernelLine + 1)
                                                 : std::string(common_file) + ":" + m[2].str());
        last = size_t(m.position(0) + m.length(0));
    }
    return out + log.substr(last);
}

std::string log_of(GLuint obj, bool program) {
    GLint len = 0;
    program ? glGetProgramiv(obj, GL_INFO_LOG_LENGTH, &len)
            : glGetShaderiv(obj, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(std::max(len, 0)), '\0');
    if (len > 0)
        program ? glGetProgramInfoLog(obj, len, nullptr, log.data())
                : glGetShaderInfoLog(obj, len, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

}  // namespace

unsigned compile_compute(const std::string& defines, const std::string& common,
                         const char* common_file, const std::string& kernel,
                         const char* kernel_file, std::string& error) {
    const std::string source = "#version 450\n" + defines + "#line 1\n" + common + "\n#line " +
                               std::to_string(kKernelLine) + "\n" + kernel;
    const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        error =
            "compile error:\n" + with_file_names(log_of(shader, false), common_file, kernel_file);
        glDeleteShader(shader);
        return 0;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    glDeleteShader(shader);
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        error = "link error:\n" + with_file_names(log_of(program, true), common_file, kernel_file);
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

}  // namespace accelscope
