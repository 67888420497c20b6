#pragma once
// A linked GLSL program from vertex + fragment sources (the embedded render/shaders/*.glsl).
#include <string>

namespace accelscope {

class ShaderProgram {
  public:
    ShaderProgram() = default;
    ~ShaderProgram();
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&& other) noexcept;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    // Compiles and links; returns an empty string or the compiler/linker log prefixed with `name`.
    std::string build(const char* name, const char* vertex_source, const char* fragment_source);

    bool valid() const { return id_ != 0; }
    unsigned id() const { return id_; }
    void use() const;
    // -1 when the uniform does not exist (or was optimised away): glUniform* ignores -1.
    int uniform(const char* name) const;

  private:
    unsigned id_ = 0;
};

}  // namespace accelscope
