#include "render/compute_shader.h"

#include <algorithm>
#include <regex>

#include "render/gl.h"

namespace accelscope {

namespace {

constexpr int kPartLines = kKernelLine - 1;  // the line numbers each part has

// "0:12(5): error" (Mesa) or "0(12) : error" (NVIDIA) with the file and its line.
std::string with_file_names(const std::string& log, std::initializer_list<ShaderPart> parts) {
    static const std::regex where(R"((^|\n)[0-9]+[:(]([0-9]+)\)?)");
    std::string out;
    size_t last = 0;
    for (std::sregex_iterator it(log.begin(), log.end(), where), end; it != end; ++it) {
        const std::smatch& m = *it;
        out += log.substr(last, size_t(m.position(0)) - last);
        const int line = std::stoi(m[2].str());
        const size_t part = std::min(size_t(std::max(line - 1, 0) / kPartLines), parts.size() - 1);
        out += m[1].str() + parts.begin()[part].file + ":" +
               std::to_string(line - int(part) * kPartLines);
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

unsigned compile_compute(const std::string& defines, std::initializer_list<ShaderPart> parts,
                         std::string& error) {
    std::string source = "#version 450\n" + defines;
    int first_line = 1;
    for (const ShaderPart& part : parts) {
        source += "#line " + std::to_string(first_line) + "\n" + part.source + "\n";
        first_line += kPartLines;
    }
    const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        error = "compile error:\n" + with_file_names(log_of(shader, false), parts);
        glDeleteShader(shader);
        return 0;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    glDeleteShader(shader);
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        error = "link error:\n" + with_file_names(log_of(program, true), parts);
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

unsigned compile_compute(const std::string& defines, const std::string& common,
                         const char* common_file, const std::string& kernel,
                         const char* kernel_file, std::string& error) {
    return compile_compute(defines, {{common_file, common}, {kernel_file, kernel}}, error);
}

}  // namespace accelscope
