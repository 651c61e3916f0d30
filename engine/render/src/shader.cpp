#include "shader.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "ccsim/render/renderer.hpp"

namespace ccsim::render::detail {
namespace {

std::string readSource(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw RenderError("shader file not found: " + path);
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || text.str().empty()) throw RenderError("cannot read shader file: " + path);
  return text.str();
}

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return std::string(log.data());
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
  glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return std::string(log.data());
}

// `defines` (lines like "#define X 1\n") go right after the #version line, which GLSL requires first.
GLuint compile(GLenum stage, const std::string& path, const std::string& defines) {
  std::string source = readSource(path);
  if (!defines.empty()) {
    const std::size_t eol = source.rfind("#version", 0) == 0 ? source.find('\n') : std::string::npos;
    if (eol == std::string::npos) throw RenderError("shader " + path + " must start with a #version line");
    source.insert(eol + 1, defines);
  }
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = shaderLog(shader);
    glDeleteShader(shader);
    const std::string variant = defines.empty() ? "" : " (with " + defines.substr(0, defines.find('\n')) + ")";
    throw RenderError("cannot compile shader " + path + variant + ":\n" + log);
  }
  return shader;
}

}  // namespace

std::string resolvePath(const std::string& dir, const std::string& name) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::path(dir) / name;
  auto absolute = std::filesystem::absolute(p, ec);
  if (ec) return p.lexically_normal().string();
  return absolute.lexically_normal().string();
}

ShaderProgram::ShaderProgram(const std::string& vertex_path, const std::string& geometry_path,
                             const std::string& fragment_path, const std::string& fragment_defines,
                             const std::string& vertex_defines)
    : label_(vertex_path + " + " + (geometry_path.empty() ? "" : geometry_path + " + ") + fragment_path +
             (fragment_defines.empty() ? "" : " with " + fragment_defines.substr(0, fragment_defines.find('\n')))) {
  std::vector<GLuint> shaders;
  try {
    shaders.push_back(compile(GL_VERTEX_SHADER, vertex_path, vertex_defines));
    if (!geometry_path.empty()) shaders.push_back(compile(GL_GEOMETRY_SHADER, geometry_path, ""));
    shaders.push_back(compile(GL_FRAGMENT_SHADER, fragment_path, fragment_defines));
  } catch (...) {
    for (GLuint s : shaders) glDeleteShader(s);
    throw;
  }
  program_ = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program_, s);
  glLinkProgram(program_);
  for (GLuint s : shaders) {
    glDetachShader(program_, s);
    glDeleteShader(s);
  }
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = programLog(program_);
    glDeleteProgram(program_);
    program_ = 0;
    throw RenderError("cannot link shader program " + label_ + ":\n" + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_ != 0) glDeleteProgram(program_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : program_(std::exchange(other.program_, 0)), label_(std::move(other.label_)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (program_ != 0) glDeleteProgram(program_);
    program_ = std::exchange(other.program_, 0);
    label_ = std::move(other.label_);
  }
  return *this;
}

GLint ShaderProgram::uniform(const char* name) const {
  return glGetUniformLocation(program_, name);
}

}  // namespace ccsim::render::detail
