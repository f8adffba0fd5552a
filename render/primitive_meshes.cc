#include "render/primitive_meshes.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace cartpole {
namespace {

void push(std::vector<float>& out, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  out.insert(out.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}

void push_triangle(std::vector<float>& out, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                   const Eigen::Vector3f& c, const Eigen::Vector3f& n) {
  push(out, a, n);
  push(out, b, n);
  push(out, c, n);
}

float angle(int i, int segments) {
  return 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(segments);
}

}  // namespace

GpuMesh::GpuMesh(const std::vector<float>& vertices)
    : vertex_count_(static_cast<int>(vertices.size() / 6)) {
  glGenVertexArrays(1, &vertex_array_);
  glBindVertexArray(vertex_array_);
  glGenBuffers(1, &vertex_buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
               GL_STATIC_DRAW);
  const GLsizei stride = 6 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
  glDeleteBuffers(1, &vertex_buffer_);
  glDeleteVertexArrays(1, &vertex_array_);
}

void GpuMesh::draw() const {
  glBindVertexArray(vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, vertex_count_);
}

std::vector<float> unit_box_vertices() {
  std::vector<float> out;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = sign;
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * 0.5f;
      const Eigen::Vector3f v = Eigen::Vector3f::Unit((axis + 2) % 3) * 0.5f * sign;
      const Eigen::Vector3f c = n * 0.5f;
      push_triangle(out, c - u - v, c + u - v, c + u + v, n);
      push_triangle(out, c - u - v, c + u + v, c - u + v, n);
    }
  }
  return out;
}

std::vector<float> unit_cylinder_vertices(int segments) {
  std::vector<float> out;
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  for (int i = 0; i < segments; ++i) {
    const float a0 = angle(i, segments);
    const float a1 = angle(i + 1, segments);
    const Eigen::Vector3f r0(std::cos(a0), std::sin(a0), 0.0f);
    const Eigen::Vector3f r1(std::cos(a1), std::sin(a1), 0.0f);
    const Eigen::Vector3f top = 0.5f * up;
    push(out, r0 - top, r0);
    push(out, r1 - top, r1);
    push(out, r1 + top, r1);
    push(out, r0 - top, r0);
    push(out, r1 + top, r1);
    push(out, r0 + top, r0);
    push_triangle(out, top, r0 + top, r1 + top, up);
    push_triangle(out, -top, r1 - top, r0 - top, -up);
  }
  return out;
}

std::vector<float> unit_sphere_vertices(int rings, int segments) {
  std::vector<float> out;
  auto point = [&](int ring, int segment) {
    const float polar = std::numbers::pi_v<float> * static_cast<float>(ring) / static_cast<float>(rings);
    const float azimuth = angle(segment, segments);
    return Eigen::Vector3f(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                           std::cos(polar));
  };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const Eigen::Vector3f a = point(r, s), b = point(r + 1, s), c = point(r + 1, s + 1), d = point(r, s + 1);
      push(out, a, a);
      push(out, b, b);
      push(out, c, c);
      push(out, a, a);
      push(out, c, c);
      push(out, d, d);
    }
  }
  return out;
}

std::vector<float> unit_cone_vertices(int segments) {
  std::vector<float> out;
  const Eigen::Vector3f apex = Eigen::Vector3f::UnitZ();
  for (int i = 0; i < segments; ++i) {
    const float a0 = angle(i, segments);
    const float a1 = angle(i + 1, segments);
    const Eigen::Vector3f r0(std::cos(a0), std::sin(a0), 0.0f);
    const Eigen::Vector3f r1(std::cos(a1), std::sin(a1), 0.0f);
    // Side normals tilt up by 45 degrees for the unit cone (radius = height).
    const Eigen::Vector3f n0 = (r0 + apex).normalized();
    const Eigen::Vector3f n1 = (r1 + apex).normalized();
    push(out, r0, n0);
    push(out, r1, n1);
    push(out, apex, (n0 + n1).normalized());
    push_triangle(out, Eigen::Vector3f::Zero(), r1, r0, -apex);
  }
  return out;
}

}  // namespace cartpole
