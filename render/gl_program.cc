#include "render/gl_program.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

unsigned compile(const std::string& name, GLenum stage, const char* source) {
  const unsigned shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw Error("GL: the " + std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                " shader of '" + name + "' does not compile: " + log);
  }
  return shader;
}

}  // namespace

GlProgram::GlProgram(const std::string& name, const char* vertex_source, const char* fragment_source)
    : name_(name) {
  const unsigned vertex = compile(name, GL_VERTEX_SHADER, vertex_source);
  const unsigned fragment = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok == 0) {
    char log[2048] = {};
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    glDeleteProgram(program_);
    throw Error("GL: the program '" + name + "' does not link: " + log);
  }
}

GlProgram::~GlProgram() { glDeleteProgram(program_); }

void GlProgram::use() const { glUseProgram(program_); }

int GlProgram::location(const char* uniform) const { return glGetUniformLocation(program_, uniform); }

void GlProgram::set(const char* uniform, const Eigen::Matrix4f& value) const {
  glUniformMatrix4fv(location(uniform), 1, GL_FALSE, value.data());  // Eigen is column-major, as GL
}
void GlProgram::set(const char* uniform, const Eigen::Matrix3f& value) const {
  glUniformMatrix3fv(location(uniform), 1, GL_FALSE, value.data());
}
void GlProgram::set(const char* uniform, const Eigen::Vector4f& value) const {
  glUniform4fv(location(uniform), 1, value.data());
}
void GlProgram::set(const char* uniform, const Eigen::Vector3f& value) const {
  glUniform3fv(location(uniform), 1, value.data());
}
void GlProgram::set(const char* uniform, const Eigen::Vector2f& value) const {
  glUniform2fv(location(uniform), 1, value.data());
}
void GlProgram::set(const char* uniform, float value) const { glUniform1f(location(uniform), value); }
void GlProgram::set(const char* uniform, int value) const { glUniform1i(location(uniform), value); }

}  // namespace cartpole
