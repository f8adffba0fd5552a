// How the scene looks: the shaders, the colours, the camera and ground constants, and the frames
// things along the track are laid in. Shared by scene_renderer.cc (setup, meshes, camera, the
// frame) and scene_drawing.cc (ground, track, force arrows, HUD). Private to render/.
#pragma once

#include <Eigen/Geometry>

#include <numbers>

namespace cartpole::scene {

inline constexpr const char* lit_vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat3 normal_matrix;
uniform mat4 view_projection;
out vec3 world_position;
out vec3 world_normal;
void main() {
  vec4 p = model * vec4(position, 1.0);
  world_position = p.xyz;
  world_normal = normal_matrix * normal;
  gl_Position = view_projection * p;
}
)";

// Directional + ambient (Lambert) lighting.
inline constexpr const char* lit_fragment_shader = R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
uniform vec4 color;
uniform vec3 light_direction;
out vec4 fragment;
void main() {
  vec3 n = normalize(world_normal);
  float diffuse = abs(dot(n, light_direction));
  vec3 rgb = color.rgb * (0.38 + 0.62 * diffuse);
  fragment = vec4(rgb, color.a);
}
)";

// The ground's 1 m grid: GL_LINES on the ground plane (z = offset.z), flat colour. Vertices are
// integer offsets from the grid centre (offset.xy, a whole number of metres).
inline constexpr const char* grid_vertex_shader = R"(#version 330 core
layout(location = 0) in vec2 position;
uniform vec3 offset;
uniform mat4 view_projection;
void main() {
  gl_Position = view_projection * vec4(position + offset.xy, offset.z, 1.0);
}
)";
inline constexpr const char* grid_fragment_shader = R"(#version 330 core
uniform vec4 color;
out vec4 fragment;
void main() { fragment = color; }
)";

// m: grid lines span +-this around the camera target. Farther out they crowd into the few rows
// under the horizon, and every line costs llvmpipe time (about 6 us each at 640x480, 4x MSAA).
inline constexpr int grid_half_extent = 25;
inline constexpr double ground_half_size = 300.0;  // m: the ground reaches this far beyond the target
inline constexpr double far_plane = 400.0, near_plane = 0.05;
inline const Eigen::Vector3f light_direction = Eigen::Vector3f(-0.35f, -0.55f, 0.76f).normalized();

inline const Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();  // gravity is along -z of the world
inline const Eigen::Vector4d applied_force_color{0.10, 0.70, 0.22, 1.0};
inline const Eigen::Vector4d disturbance_color{0.86, 0.08, 0.12, 1.0};
inline const Eigen::Vector4d track_color{0.22, 0.22, 0.25, 1.0};
inline const Eigen::Vector4d tick_color{0.97, 0.97, 0.97, 1.0};
inline const Eigen::Vector4d ground_color{0.58, 0.63, 0.55, 1.0};
inline constexpr double track_offset = 0.28;  // m toward the camera from the cart's line
inline constexpr double camera_elevation = 14.0 * std::numbers::pi / 180.0;


// The frame's axes for things laid along the track: x along the cart direction, y away from
// the camera, z up.
inline Eigen::Matrix3d track_axes(const Eigen::Vector3d& e_W) {
  const Eigen::Vector3d forward = up_W.cross(e_W).normalized();
  Eigen::Matrix3d R;
  R.col(0) = e_W;
  R.col(1) = forward;
  R.col(2) = e_W.cross(forward);
  return R;
}

inline Eigen::Affine3d placed(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector3d& size) {
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  X.translate(centre);
  X.linear() = R * size.asDiagonal();
  return X;
}

}  // namespace cartpole::scene
