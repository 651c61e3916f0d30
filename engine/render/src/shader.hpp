#pragma once
// GLSL program loading from files; errors name the resolved path and carry the GL info log.
#include <string>

#include "gl_headers.hpp"

namespace ccsim::render::detail {

// Owns one linked program. Requires a current GL context for construction and destruction.
class ShaderProgram {
 public:
  ShaderProgram() = default;
  // The geometry path may be empty (no geometry stage); `fragment_defines` ("#define X 1\n" lines) are
  // inserted after the fragment shader's #version line, `vertex_defines` after the vertex shader's
  // (compile-time variants). Throws RenderError.
  ShaderProgram(const std::string& vertex_path, const std::string& geometry_path, const std::string& fragment_path,
                const std::string& fragment_defines = "", const std::string& vertex_defines = "");
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return program_; }
  // Location of a uniform, or -1 when the linker optimised it out (setting -1 is a no-op in GL), so edited
  // shaders that stop using an input keep working.
  GLint uniform(const char* name) const;

 private:
  GLuint program_ = 0;
  std::string label_;
};

// Resolves `name` inside `dir` to an absolute, normalised path string (for messages and loading).
std::string resolvePath(const std::string& dir, const std::string& name);

}  // namespace ccsim::render::detail
