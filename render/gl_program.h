// A linked GLSL program (vertex + fragment shader), RAII, with uniform setters. Needs a current
// GL context (OsmesaContext).
#pragma once

#include <Eigen/Core>
#include <string>

namespace cartpole {

class GlProgram {
 public:
  // Throws cartpole::Error with the GLSL compiler/linker log on failure (a broken build, not
  // user input, but the message must still say which shader).
  GlProgram(const std::string& name, const char* vertex_source, const char* fragment_source);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  void use() const;
  void set(const char* uniform, const Eigen::Matrix4f& value) const;
  void set(const char* uniform, const Eigen::Matrix3f& value) const;
  void set(const char* uniform, const Eigen::Vector4f& value) const;
  void set(const char* uniform, const Eigen::Vector3f& value) const;
  void set(const char* uniform, const Eigen::Vector2f& value) const;
  void set(const char* uniform, float value) const;
  void set(const char* uniform, int value) const;

 private:
  int location(const char* uniform) const;
  std::string name_;
  unsigned program_ = 0;
};

}  // namespace cartpole
