#include "render/shader_program.h"

#include <utility>

#include "render/gl.h"

namespace accelscope {

namespace {

std::string shader_log(GLuint shader) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(len > 0 ? len : 0), '\0');
    if (len > 0) glGetShaderInfoLog(shader, len, nullptr, log.data());
    return log;
}

GLuint compile(GLenum stage, const char* source, std::string& error) {
    const GLuint s = glCreateShader(stage);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = GL_FALSE;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        error = shader_log(s);
        glDeleteShader(s);
        return 0;
    }
    return s;
}

}  // namespace

ShaderProgram::~ShaderProgram() {
    if (id_) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : id_(std::exchange(other.id_, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
    if (this != &other) {
        if (id_) glDeleteProgram(id_);
        id_ = std::exchange(other.id_, 0);
    }
    return *this;
}

std::string ShaderProgram::build(const char* name, const char* vertex_source,
                                 const char* fragment_source) {
    std::string log;
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source, log);
    if (!vs) return std::string(name) + " vertex shader: " + log;
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source, log);
    if (!fs) {
        glDeleteShader(vs);
        return std::string(name) + " fragment shader: " + log;
    }
    const GLuint prog = glCreateProgram();
    glAttachShader(prog, vs);
    glAttachShader(prog, fs);
    glLinkProgram(prog);
    glDeleteShader(vs);  // flagged for deletion; freed with the program
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
        std::string link_log(size_t(len > 0 ? len : 0), '\0');
        if (len > 0) glGetProgramInfoLog(prog, len, nullptr, link_log.data());
        glDeleteProgram(prog);
        return std::string(name) + " link: " + link_log;
    }
    if (id_) glDeleteProgram(id_);
    id_ = prog;
    return {};
}

void ShaderProgram::use() const { glUseProgram(id_); }

int ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

}  // namespace accelscope
