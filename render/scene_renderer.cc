#include "cartpole/render/scene_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>

#include "render/gl_program.h"
#include "render/hud_text.h"
#include "cartpole/render/osmesa_context.h"
#include "render/mesh_loader.h"
#include "render/primitive_meshes.h"
#include "cartpole/core/error.h"
#include "cartpole/model/cart_pole_geometry.h"
#include "cartpole/model/mesh_uri.h"

namespace cartpole {
namespace {

constexpr const char* lit_vertex_shader = R"(#version 330 core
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
constexpr const char* lit_fragment_shader = R"(#version 330 core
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
constexpr const char* grid_vertex_shader = R"(#version 330 core
layout(location = 0) in vec2 position;
uniform vec3 offset;
uniform mat4 view_projection;
void main() {
  gl_Position = view_projection * vec4(position + offset.xy, offset.z, 1.0);
}
)";
constexpr const char* grid_fragment_shader = R"(#version 330 core
uniform vec4 color;
out vec4 fragment;
void main() { fragment = color; }
)";

// m: grid lines span +-this around the camera target. Farther out they crowd into the few rows
// under the horizon, and every line costs llvmpipe time (about 6 us each at 640x480, 4x MSAA).
constexpr int grid_half_extent = 25;
constexpr double ground_half_size = 300.0;  // m: the ground reaches this far beyond the target
constexpr double far_plane = 400.0, near_plane = 0.05;
const Eigen::Vector3f light_direction = Eigen::Vector3f(-0.35f, -0.55f, 0.76f).normalized();

const Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();  // gravity is along -z of the world
const Eigen::Vector4d applied_force_color{0.10, 0.70, 0.22, 1.0};
const Eigen::Vector4d disturbance_color{0.86, 0.08, 0.12, 1.0};
const Eigen::Vector4d track_color{0.22, 0.22, 0.25, 1.0};
const Eigen::Vector4d tick_color{0.97, 0.97, 0.97, 1.0};
const Eigen::Vector4d ground_color{0.58, 0.63, 0.55, 1.0};
constexpr double track_offset = 0.28;  // m toward the camera from the cart's line
constexpr double camera_elevation = 14.0 * std::numbers::pi / 180.0;

// The corners of a visual's bounding box in its link frame (enough for extents); `mesh` is the
// loaded file of a mesh visual.
std::vector<Eigen::Vector3d> visual_points(const Visual& v, const MeshData* mesh) {
  Eigen::AlignedBox3d box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  switch (v.geometry.type) {
    case Geometry::Type::box: box = {-v.geometry.box_size / 2.0, v.geometry.box_size / 2.0}; break;
    case Geometry::Type::cylinder: {
      const Eigen::Vector3d half(v.geometry.radius, v.geometry.radius, v.geometry.length / 2.0);
      box = {-half, half};
      break;
    }
    case Geometry::Type::sphere:
      box = {Eigen::Vector3d::Constant(-v.geometry.radius), Eigen::Vector3d::Constant(v.geometry.radius)};
      break;
    case Geometry::Type::mesh: box = mesh->bounds; break;
  }
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) {
    points.push_back(v.origin.isometry() * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  }
  return points;
}

// Each visual's mesh file, read through `cache`: [link][visual], null for primitives. Throws
// cartpole::Error reading "link 'pole' (line 23), visual 1: mesh 'REF' (in FILE.urdf): why".
std::vector<std::vector<const MeshData*>> load_visual_meshes(const ModelDescription& model,
                                                             const std::vector<std::string>& package_paths,
                                                             MeshCache& cache) {
  std::vector<std::vector<const MeshData*>> meshes(model.links.size());
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& link = model.links[i];
    for (size_t j = 0; j < link.visuals.size(); ++j) {
      const Geometry& geometry = link.visuals[j].geometry;
      meshes[i].push_back(nullptr);
      if (geometry.type != Geometry::Type::mesh) continue;
      const std::string where = "link '" + link.name + "'" +
                                (link.source_line > 0 ? " (line " + std::to_string(link.source_line) + ")" : "") +
                                ", visual " + std::to_string(j + 1) + ": ";
      std::filesystem::path file;
      try {
        file = resolve_mesh_uri(geometry.mesh_filename, model.source_path, package_paths);
      } catch (const Error& e) {
        throw Error(where + e.what());
      }
      try {
        meshes[i].back() = &cache.get(file, geometry.mesh_scale);
      } catch (const Error& e) {
        throw Error(where + "mesh '" + geometry.mesh_filename + "' (in " + model.source_path + "): " + e.what());
      }
    }
  }
  return meshes;
}

// The frame's axes for things laid along the track: x along the cart direction, y away from
// the camera, z up.
Eigen::Matrix3d track_axes(const Eigen::Vector3d& e_W) {
  const Eigen::Vector3d forward = up_W.cross(e_W).normalized();
  Eigen::Matrix3d R;
  R.col(0) = e_W;
  R.col(1) = forward;
  R.col(2) = e_W.cross(forward);
  return R;
}

Eigen::Affine3d placed(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector3d& size) {
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  X.translate(centre);
  X.linear() = R * size.asDiagonal();
  return X;
}

}  // namespace

void check_mesh_visuals(const ModelDescription& model, const std::vector<std::string>& package_paths) {
  MeshCache cache;
  load_visual_meshes(model, package_paths, cache);
}

SceneRenderer::SceneRenderer(const ModelDescription& model, std::vector<DisturbanceDrawing> disturbances,
                             OverlayScales scales, const VideoSettings& settings, std::string scenario_name,
                             double fixed_camera_x)
    : model_(model),
      disturbances_(std::move(disturbances)),
      scales_(std::move(scales)),
      settings_(settings),
      scenario_name_(std::move(scenario_name)),
      fixed_camera_x_(fixed_camera_x),
      fixed_camera_(settings.camera == "fixed"),
      width_(settings.width),
      height_(settings.height) {
  // Mesh files first (before any GL set-up, so a missing one fails fast), kept on the CPU until
  // uploaded below.
  MeshCache mesh_cache;
  const std::vector<std::vector<const MeshData*>> mesh_data =
      load_visual_meshes(model, settings.package_paths, mesh_cache);
  for (size_t i = 0; i < model.links.size(); ++i) {
    visual_points_.emplace_back();
    for (size_t j = 0; j < model.links[i].visuals.size(); ++j) {
      visual_points_.back().push_back(visual_points(model.links[i].visuals[j], mesh_data[i][j]));
    }
  }

  if (scales_.disturbance_references.size() != disturbances_.size()) {
    scales_.disturbance_references.assign(disturbances_.size(), 1.0);
  }
  const CartPoleGeometry geometry = geometry_from_model(model);
  e_W_ = geometry.e_W;
  a_W_ = geometry.a_W;

  // Pole tip: the visual point farthest from the pivot (the pole frame's origin, on the axis).
  p_P_tip_ = 2.0 * geometry.p_P_com;
  double farthest = p_P_tip_.norm();
  const std::vector<const MeshData*>& pole_meshes = mesh_data[static_cast<size_t>(model.pole_link)];
  for (size_t j = 0; j < model.pole().visuals.size(); ++j) {
    const Visual& visual = model.pole().visuals[j];
    if (const MeshData* mesh = pole_meshes[j]) {
      // A mesh's farthest vertex (its shape has no axis to follow).
      const Eigen::Isometry3d X_PV = visual.origin.isometry();
      for (size_t k = 0; k < 3 * mesh->triangle_count(); ++k) {
        const Eigen::Vector3d p = X_PV * mesh->position(k);
        if (p.norm() > farthest) {
          farthest = p.norm();
          p_P_tip_ = p;
        }
      }
      continue;
    }
    const Eigen::Vector3d centre = visual.origin.translation;
    // The far end along the visual's own axis through its centre (rod tip, not a rim corner).
    const Eigen::Vector3d axis = visual.origin.rotation.col(2);
    double half = 0.0;
    switch (visual.geometry.type) {
      case Geometry::Type::box: half = visual.geometry.box_size.z() / 2.0; break;
      case Geometry::Type::cylinder: half = visual.geometry.length / 2.0; break;
      case Geometry::Type::sphere: half = visual.geometry.radius; break;
      case Geometry::Type::mesh: break;
    }
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(centre + half * axis), Eigen::Vector3d(centre - half * axis)}) {
      if (p.norm() > farthest) {
        farthest = p.norm();
        p_P_tip_ = p;
      }
    }
  }
  pole_length_ = std::max(farthest, 0.1);

  // Ground just below the lowest visual at the reference configuration.
  double lowest = 0.0;
  bool any = false;
  const JointState zero;
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Eigen::Isometry3d X_WL = link_pose_in_world(model, static_cast<int>(i), zero);
    for (const std::vector<Eigen::Vector3d>& points : visual_points_[i]) {
      for (const Eigen::Vector3d& p : points) {
        const double z = (X_WL * p).dot(up_W);
        lowest = any ? std::min(lowest, z) : z;
        any = true;
      }
    }
  }
  ground_z_ = (any ? lowest : -0.2) - 0.01;

  context_ = std::make_unique<OsmesaContext>(width_, height_);
  lit_program_ = std::make_unique<GlProgram>("lit scene", lit_vertex_shader, lit_fragment_shader);
  box_ = std::make_unique<GpuMesh>(unit_box_vertices());
  cylinder_ = std::make_unique<GpuMesh>(unit_cylinder_vertices(32));
  sphere_ = std::make_unique<GpuMesh>(unit_sphere_vertices(16, 32));
  cone_ = std::make_unique<GpuMesh>(unit_cone_vertices(24));
  std::map<const MeshData*, const GpuMesh*> uploaded;  // a file several visuals share goes up once
  for (const std::vector<const MeshData*>& link_meshes : mesh_data) {
    visual_meshes_.emplace_back();
    for (const MeshData* data : link_meshes) {
      const GpuMesh* mesh = nullptr;
      if (data != nullptr) {
        const GpuMesh*& upload = uploaded[data];
        if (upload == nullptr) {
          mesh_files_.push_back(std::make_unique<GpuMesh>(data->vertices));
          upload = mesh_files_.back().get();
        }
        mesh = upload;
      }
      visual_meshes_.back().push_back(mesh);
    }
  }
  grid_program_ = std::make_unique<GlProgram>("ground grid", grid_vertex_shader, grid_fragment_shader);
  std::vector<float> grid;
  for (int i = -grid_half_extent; i <= grid_half_extent; ++i) {
    const float a = static_cast<float>(i), h = static_cast<float>(grid_half_extent);
    grid.insert(grid.end(), {a, -h, a, h, -h, a, h, a});  // x = i and y = i
  }
  grid_vertex_count_ = static_cast<int>(grid.size() / 2);
  glGenVertexArrays(1, &grid_vertex_array_);
  glBindVertexArray(grid_vertex_array_);
  glGenBuffers(1, &grid_vertex_buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, grid_vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(grid.size() * sizeof(float)), grid.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
  hud_font_ = std::make_unique<HudText>(CARTPOLE_HUD_FONT, std::max(11, height_ / 30));
  label_font_ = std::make_unique<HudText>(CARTPOLE_HUD_FONT, std::max(10, height_ / 40));
}

SceneRenderer::~SceneRenderer() {
  // GL objects go before the context, deleted in it (a later renderer's may be current here).
  context_->make_current();
  label_font_.reset();
  hud_font_.reset();
  mesh_files_.clear();
  cone_.reset();
  sphere_.reset();
  cylinder_.reset();
  box_.reset();
  glDeleteBuffers(1, &grid_vertex_buffer_);
  glDeleteVertexArrays(1, &grid_vertex_array_);
  grid_program_.reset();
  lit_program_.reset();
  context_.reset();
}

const std::uint8_t* SceneRenderer::rgba() const { return context_->rgba(); }
const std::string& SceneRenderer::gl_renderer() const { return context_->gl_renderer(); }

Eigen::Matrix4d SceneRenderer::view_projection(const FrameState& state) const {
  JointState camera_q;
  camera_q.x = fixed_camera_ ? fixed_camera_x_ : state.q.x;
  const Eigen::Vector3d target = link_pose_in_world(model_, model_.cart_link, camera_q).translation() +
                                 up_W * (0.4 * pole_length_);
  const Eigen::Vector3d forward = up_W.cross(e_W_).normalized();  // e_W appears to the right
  const Eigen::Vector3d eye = target - forward * (settings_.distance * std::cos(camera_elevation)) +
                              up_W * (settings_.distance * std::sin(camera_elevation));
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up_W).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = s.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -s.dot(eye);
  view(1, 3) = -u.dot(eye);
  view(2, 3) = f.dot(eye);

  const double aspect = static_cast<double>(width_) / static_cast<double>(height_);
  const double near = near_plane, far = far_plane;
  const double cot = 1.0 / std::tan(settings_.fov_deg * std::numbers::pi / 360.0);
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = cot / aspect;
  projection(1, 1) = cot;
  projection(2, 2) = (far + near) / (near - far);
  projection(2, 3) = 2.0 * far * near / (near - far);
  projection(3, 2) = -1.0;
  return projection * view;
}

Eigen::Vector2d SceneRenderer::pixel_of(const Eigen::Vector3d& p_W, const FrameState& state) const {
  const Eigen::Vector4d clip = view_projection(state) * p_W.homogeneous();
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return {(ndc.x() + 1.0) / 2.0 * width_, (1.0 - ndc.y()) / 2.0 * height_};
}

Eigen::Vector4d SceneRenderer::hud_rectangle() const {
  const double line = hud_font_->line_height();
  const double rows = 5.0 + static_cast<double>(disturbances_.size());
  return {10.0, 10.0, hud_font_->text_width("theta = -0.00000 rad  ") + 20.0, rows * line + 14.0};
}

void SceneRenderer::draw_mesh(const GpuMesh& mesh, const Eigen::Affine3d& X_W_mesh,
                              const Eigen::Vector4d& rgba) const {
  lit_program_->set("model", Eigen::Matrix4f(X_W_mesh.matrix().cast<float>()));
  lit_program_->set("normal_matrix", Eigen::Matrix3f(X_W_mesh.linear().inverse().transpose().cast<float>()));
  lit_program_->set("color", rgba.cast<float>().eval());
  mesh.draw();
}

void SceneRenderer::draw_arrow(const Eigen::Vector3d& tail, const Eigen::Vector3d& head,
                               const Eigen::Vector4d& rgba) const {
  const Eigen::Vector3d d = head - tail;
  const double length = d.norm();
  if (length < 1e-6) return;
  const Eigen::Vector3d n = d / length;
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
  const double head_length = std::min(0.4 * length, 0.09);
  const double shaft_length = length - head_length;
  draw_mesh(*cylinder_, placed(tail + n * (shaft_length / 2.0), R, Eigen::Vector3d(0.012, 0.012, shaft_length)),
            rgba);
  draw_mesh(*cone_, placed(tail + n * shaft_length, R, Eigen::Vector3d(0.035, 0.035, head_length)), rgba);
}

int SceneRenderer::ground_rows(const FrameState& state) const {
  // The camera has no roll and the ground is a horizontal plane, so the ground's far edge (its
  // boundary ground_half_size beyond the target, or the far plane's cut, whichever is nearer) is a
  // horizontal line on screen: the ground is every row below it.
  JointState camera_q;
  camera_q.x = fixed_camera_ ? fixed_camera_x_ : state.q.x;
  const Eigen::Vector3d centre = link_pose_in_world(model_, model_.cart_link, camera_q).translation();
  const Eigen::Vector3d forward = track_axes(e_W_).col(1);
  const Eigen::Vector3d g0 = centre + up_W * (ground_z_ - centre.dot(up_W));
  const Eigen::Matrix4d vp = view_projection(state);
  const double w0 = (vp * g0.homogeneous()).w();  // view depth on the ground below the target
  const double slope = (vp * (g0 + forward).homogeneous()).w() - w0;  // per m forward
  double t = ground_half_size;
  if (slope > 0.0) t = std::min(t, (far_plane - w0) / slope);
  const Eigen::Vector4d clip = vp * (g0 + forward * t).homogeneous();
  if (clip.w() <= 0.0) return height_;
  const double row_from_top = (1.0 - clip.y() / clip.w()) / 2.0 * height_;
  return static_cast<int>(std::clamp(std::lround(height_ - row_from_top), 0L, static_cast<long>(height_)));
}

void SceneRenderer::draw_ground(const FrameState& state) {
  const int rows = ground_rows(state);
  if (rows <= 0) {
    const Eigen::Vector3f sky = background_color();
    glClearColor(sky.x(), sky.y(), sky.z(), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    return;
  }
  // A flat horizontal plane under a directional light has one colour (the lit shader's Lambert
  // term for the up normal); the grid lines darken it by 22%.
  const float diffuse = std::abs(light_direction.dot(up_W.cast<float>()));
  const Eigen::Vector3f ground = ground_color.head<3>().cast<float>() * (0.38f + 0.62f * diffuse);
  // Clear the whole frame to the ground's colour (an unscissored clear is llvmpipe's fast path),
  // then the rows above the horizon, usually the smaller part, to the sky's.
  glClearColor(ground.x(), ground.y(), ground.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  if (rows < height_) {
    const Eigen::Vector3f sky = background_color();
    glScissor(0, rows, width_, height_ - rows);
    glClearColor(sky.x(), sky.y(), sky.z(), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glScissor(0, 0, width_, rows);
  // The ground is the farthest thing drawn: no depth test or write for it.
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  JointState camera_q;
  camera_q.x = fixed_camera_ ? fixed_camera_x_ : state.q.x;
  const Eigen::Vector3d centre = link_pose_in_world(model_, model_.cart_link, camera_q).translation();
  grid_program_->use();
  grid_program_->set("view_projection", view_projection(state).cast<float>().eval());
  grid_program_->set("offset", Eigen::Vector3f(static_cast<float>(std::round(centre.x())),
                                               static_cast<float>(std::round(centre.y())),
                                               static_cast<float>(ground_z_)));
  const Eigen::Vector3f line = ground * (1.0f - 0.22f);
  grid_program_->set("color", Eigen::Vector4f(line.x(), line.y(), line.z(), 1.0f));
  glBindVertexArray(grid_vertex_array_);
  glDrawArrays(GL_LINES, 0, grid_vertex_count_);
  glDepthMask(GL_TRUE);
  glDisable(GL_SCISSOR_TEST);
}

void SceneRenderer::draw_ground_and_track(const FrameState& state) {
  JointState camera_q;
  camera_q.x = fixed_camera_ ? fixed_camera_x_ : state.q.x;
  const Eigen::Vector3d cart_origin0 = link_pose_in_world(model_, model_.cart_link, JointState{}).translation();
  const Eigen::Vector3d centre = link_pose_in_world(model_, model_.cart_link, camera_q).translation();
  const Eigen::Matrix3d R = track_axes(e_W_);
  const Eigen::Vector3d forward = R.col(1);
  auto on_ground = [&](const Eigen::Vector3d& p, double height) {
    return p + up_W * (ground_z_ - p.dot(up_W) + height);
  };


  // The track: a strip with a tick every 1 m and a longer one every 5 m, over the visible range.
  const double half_view = settings_.distance * std::tan(settings_.fov_deg * std::numbers::pi / 360.0) *
                           static_cast<double>(width_) / static_cast<double>(height_);
  const double range = 3.0 * half_view + 6.0;
  const double s_centre = (centre - cart_origin0).dot(e_W_);
  const Eigen::Vector3d line0 = on_ground(cart_origin0 - forward * track_offset, 0.0);
  draw_mesh(*box_, placed(line0 + e_W_ * s_centre + up_W * 0.002, R, Eigen::Vector3d(2.0 * range, 0.05, 0.004)),
            track_color);
  struct Label {
    Eigen::Vector3d p;
    long metres;
  };
  std::vector<Label> labels;
  for (long n = static_cast<long>(std::ceil(s_centre - range)); n <= static_cast<long>(std::floor(s_centre + range));
       ++n) {
    const bool major = n % 5 == 0;
    const Eigen::Vector3d p = line0 + e_W_ * static_cast<double>(n);
    draw_mesh(*box_, placed(p + up_W * 0.01, R, Eigen::Vector3d(major ? 0.05 : 0.03, major ? 0.36 : 0.2, 0.02)),
              tick_color);
    if (major) labels.push_back({p - forward * 0.25, n});
  }
  for (const Label& label : labels) {
    const Eigen::Vector4d clip = view_projection(state) * label.p.homogeneous();
    if (clip.w() <= 0.0) continue;  // behind the camera
    const Eigen::Vector2d px = pixel_of(label.p, state);
    const std::string text = std::to_string(label.metres) + " m";
    const float w = label_font_->text_width(text);
    if (px.x() < -w || px.x() > static_cast<float>(width_) + w) continue;
    label_font_->add_text(text, static_cast<float>(px.x()) - w / 2.0f,
                          static_cast<float>(px.y()) + static_cast<float>(label_font_->line_height()) * 0.8f,
                          Eigen::Vector4f(0.12f, 0.12f, 0.14f, 1.0f));
  }
}

void SceneRenderer::draw_overlays(const FrameState& state) {
  const double max_length = scales_.max_arrow_length;
  auto scaled = [&](double value, double reference) {
    return reference > 0.0 ? max_length * std::min(std::abs(value) / reference, 1.0) : 0.0;
  };
  // Cart centre and half-length along e_W from the cart's visuals (link origin if none).
  const Eigen::Isometry3d X_W_cart = link_pose_in_world(model_, model_.cart_link, state.q);
  Eigen::Vector3d cart_centre = X_W_cart.translation();
  double cart_half_length = 0.05;
  if (!model_.cart().visuals.empty()) {
    cart_centre = X_W_cart * model_.cart().visuals.front().origin.translation;
    for (const Eigen::Vector3d& p : visual_points_[static_cast<size_t>(model_.cart_link)].front()) {
      cart_half_length = std::max(cart_half_length, std::abs((X_W_cart * p - cart_centre).dot(e_W_)));
    }
  }
  if (state.cart_force != 0.0) {
    const Eigen::Vector3d direction = e_W_ * (state.cart_force > 0.0 ? 1.0 : -1.0);
    const Eigen::Vector3d tail = cart_centre + direction * cart_half_length;
    draw_arrow(tail, tail + direction * scaled(state.cart_force, scales_.cart_force_reference), applied_force_color);
  }
  const Eigen::Vector3d forward = up_W.cross(e_W_).normalized();
  const Eigen::Isometry3d X_W_pole = link_pose_in_world(model_, model_.pole_link, state.q);
  for (size_t i = 0; i < disturbances_.size() && i < state.disturbance_values.size(); ++i) {
    const double value = state.disturbance_values[i];
    if (value == 0.0) continue;
    const DisturbanceDrawing& d = disturbances_[i];
    const double length = scaled(value, scales_.disturbance_references[i]);
    const double sign = value > 0.0 ? 1.0 : -1.0;
    switch (d.anchor) {
      case DisturbanceDrawing::Anchor::pole_tip_tangent: {
        // A torque about a_W, drawn as the tangential push it gives the tip (+ tilts toward +theta).
        const Eigen::Vector3d tip = X_W_pole * p_P_tip_;
        const Eigen::Vector3d tangent = a_W_.cross(tip - X_W_pole.translation()).normalized() * sign;
        draw_arrow(tip, tip + tangent * length, disturbance_color);
        break;
      }
      case DisturbanceDrawing::Anchor::cart_axis: {
        const Eigen::Vector3d direction = e_W_ * sign;
        const Eigen::Vector3d tail = cart_centre - forward * 0.15 + direction * cart_half_length;
        draw_arrow(tail, tail + direction * length, disturbance_color);
        break;
      }
      case DisturbanceDrawing::Anchor::link_point: {
        const Eigen::Isometry3d X_W_link = link_pose_in_world(model_, d.link, state.q);
        const Eigen::Vector3d p(d.point[0], d.point[1], d.point[2]);
        const Eigen::Vector3d v(d.direction[0], d.direction[1], d.direction[2]);
        const Eigen::Vector3d point = d.point_in_world ? p : Eigen::Vector3d(X_W_link * p);
        Eigen::Vector3d direction = d.direction_in_world ? v : Eigen::Vector3d(X_W_link.linear() * v);
        if (direction.norm() == 0.0) break;
        direction.normalize();
        draw_arrow(point - direction * length, point, disturbance_color);  // pushing at the point
        break;
      }
    }
  }
}

void SceneRenderer::draw_hud(const FrameState& state) {
  const Eigen::Vector4d r = hud_rectangle();
  const float x = static_cast<float>(r[0]), y = static_cast<float>(r[1]);
  hud_font_->add_rectangle(x, y, static_cast<float>(r[2]), static_cast<float>(r[3]),
                           Eigen::Vector4f(0.08f, 0.09f, 0.12f, 0.72f));
  const float line = static_cast<float>(hud_font_->line_height());
  const Eigen::Vector4f white(0.97f, 0.97f, 0.97f, 1.0f);
  char buffer[160];
  float baseline = y + 7.0f + line * 0.85f;
  auto row = [&](const std::string& text, const Eigen::Vector4f& color) {
    hud_font_->add_text(text, x + 10.0f, baseline, color);
    baseline += line;
  };
  row(scenario_name_, white);
  std::snprintf(buffer, sizeof buffer, "t = %.3f s", state.t);
  row(buffer, white);
  std::snprintf(buffer, sizeof buffer, "theta = %+.5f rad", state.q.theta);
  row(buffer, white);
  std::snprintf(buffer, sizeof buffer, "x = %+.2f m", state.q.x);
  row(buffer, white);
  std::snprintf(buffer, sizeof buffer, "F = %+.3f N", state.cart_force);
  row(buffer, Eigen::Vector4f(0.45f, 0.92f, 0.5f, 1.0f));  // the applied-force arrow's green, lightened
  for (size_t i = 0; i < disturbances_.size(); ++i) {
    const double value = i < state.disturbance_values.size() ? state.disturbance_values[i] : 0.0;
    std::snprintf(buffer, sizeof buffer, "%s = %.4g%s", disturbances_[i].label.c_str(), value,
                  value != 0.0 ? "" : " (off)");
    row(buffer, value != 0.0 ? Eigen::Vector4f(1.0f, 0.35f, 0.35f, 1.0f) : Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1.0f));
  }
}

void SceneRenderer::render(const FrameState& state) {
  context_->begin_frame();
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_MULTISAMPLE);
  draw_ground(state);  // clears the colour: sky above the horizon, ground below
  glEnable(GL_DEPTH_TEST);

  lit_program_->use();
  lit_program_->set("view_projection", view_projection(state).cast<float>().eval());
  lit_program_->set("light_direction", light_direction);
  draw_ground_and_track(state);

  for (size_t i = 0; i < model_.links.size(); ++i) {
    const Eigen::Isometry3d X_WL = link_pose_in_world(model_, static_cast<int>(i), state.q);
    for (size_t j = 0; j < model_.links[i].visuals.size(); ++j) {
      const Visual& visual = model_.links[i].visuals[j];
      const Eigen::Isometry3d X_WV = X_WL * visual.origin.isometry();
      Eigen::Affine3d X = Eigen::Affine3d::Identity();
      X.translate(X_WV.translation());
      const GpuMesh* mesh = box_.get();
      Eigen::Vector3d size = visual.geometry.box_size;
      switch (visual.geometry.type) {
        case Geometry::Type::box: break;
        case Geometry::Type::cylinder:
          mesh = cylinder_.get();
          size = Eigen::Vector3d(visual.geometry.radius, visual.geometry.radius, visual.geometry.length);
          break;
        case Geometry::Type::sphere:
          mesh = sphere_.get();
          size = Eigen::Vector3d::Constant(visual.geometry.radius);
          break;
        case Geometry::Type::mesh:  // scaled when loaded: drawn at its visual frame as is
          mesh = visual_meshes_[i][j];
          size = Eigen::Vector3d::Ones();
          break;
      }
      X.linear() = X_WV.linear() * size.asDiagonal();
      draw_mesh(*mesh, X, visual.material.rgba);
    }
  }
  draw_overlays(state);
  draw_hud(state);
  // Text last, in one draw per font (labels under the HUD panel).
  label_font_->flush(width_, height_);
  hud_font_->flush(width_, height_);
  context_->finish_frame();
}

}  // namespace cartpole
