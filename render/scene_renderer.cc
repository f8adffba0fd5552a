#include "render/scene_renderer.h"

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
#include "render/osmesa_context.h"
#include "render/mesh_loader.h"
#include "render/primitive_meshes.h"
#include "render/scene_style.h"
#include "cartpole/core/error.h"
#include "src/model/cart_pole_geometry.h"
#include "src/model/mesh_uri.h"

namespace cartpole {

using namespace scene;

namespace {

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
