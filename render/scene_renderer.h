// Draws one frame of a cart-pole run: the URDF's visuals (box, cylinder, sphere, mesh files) with
// their materials at the poses of the model's own kinematics (link_pose_in_world), a ground with a
// 1 m grid, a distance-marked track (a tick every 1 m, labelled every 5 m) so travel stays
// visible when the camera follows the cart, the applied cart force and the active disturbances
// as arrows, and a HUD (scenario, t, theta, x, F). Input is the model and a FrameState sampled
// from the tape: never the physics world, so saved runs re-render without re-simulating.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "cartpole/core/signals.h"
#include "cartpole/model/model_description.h"
#include "cartpole/core/disturbance_drawing.h"
#include "src/core/video_settings.h"

namespace cartpole {

class OsmesaContext;
class GlProgram;
class GpuMesh;
class HudText;

// What one frame shows (frame_sampler.h fills it from the tape).
struct FrameState {
  double t = 0.0;                            // s
  JointState q;
  double cart_force = 0.0;                   // N, applied (after the actuator)
  std::vector<double> disturbance_values;    // per disturbance, in its telemetry unit (0 = off)
};

// Arrow lengths are |value| / reference * max_arrow_length, the references being the largest
// magnitude of each channel over the run, so arrows compare within a run and always fit.
struct OverlayScales {
  double cart_force_reference = 1.0;              // N
  std::vector<double> disturbance_references;     // per disturbance
  double max_arrow_length = 0.6;                  // m
};

// Resolves and reads every mesh visual of the model as the renderer would, so a run that will
// make a video can fail before simulating. Throws the renderer's cartpole::Error.
void check_mesh_visuals(const ModelDescription& model, const std::vector<std::string>& package_paths);

class SceneRenderer {
 public:
  // `disturbances` resolved against `model` (link indices set). Mesh visuals are resolved through
  // `settings.package_paths` (src/model/mesh_uri.h), read once each and uploaded once. Throws
  // cartpole::Error for a mesh that cannot be found or read (naming the link, the visual, the
  // reference and why), or when OSMesa/GL cannot be set up.
  SceneRenderer(const ModelDescription& model, std::vector<DisturbanceDrawing> disturbances, OverlayScales scales,
                const VideoSettings& settings, std::string scenario_name, double fixed_camera_x);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Renders into the frame buffer; rgba() is then valid (RGBA8, bottom row first).
  void render(const FrameState& state);
  const std::uint8_t* rgba() const;
  // glGetString(GL_RENDERER) of its context (llvmpipe, softpipe or a GPU driver).
  const std::string& gl_renderer() const;
  int width() const { return width_; }
  int height() const { return height_; }

  // Where a world point lands in the frame for `state`'s camera: (column from the left, row from
  // the top), in pixels. For tests and label placement.
  Eigen::Vector2d pixel_of(const Eigen::Vector3d& p_W, const FrameState& state) const;
  // The HUD panel: left, top, width, height in pixels.
  Eigen::Vector4d hud_rectangle() const;
  static Eigen::Vector3f background_color() { return {0.83f, 0.89f, 0.95f}; }
  // The pole's tip (the visual point farthest from the pivot), in the pole frame.
  const Eigen::Vector3d& pole_tip_in_pole_frame() const { return p_P_tip_; }

 private:
  Eigen::Matrix4d view_projection(const FrameState& state) const;
  void draw_mesh(const GpuMesh& mesh, const Eigen::Affine3d& X_W_mesh, const Eigen::Vector4d& rgba) const;
  void draw_arrow(const Eigen::Vector3d& tail, const Eigen::Vector3d& head, const Eigen::Vector4d& rgba) const;
  // Rows (from the bottom) the ground covers: below the horizon-parallel far edge.
  int ground_rows(const FrameState& state) const;
  void draw_ground(const FrameState& state);
  void draw_ground_and_track(const FrameState& state);
  void draw_overlays(const FrameState& state);
  void draw_hud(const FrameState& state);

  ModelDescription model_;  // its own copy (what needs the model after construction keeps a copy)
  std::vector<DisturbanceDrawing> disturbances_;
  OverlayScales scales_;
  VideoSettings settings_;
  std::string scenario_name_;
  double fixed_camera_x_;
  bool fixed_camera_;  // settings_.camera, decided once rather than compared per frame
  int width_;
  int height_;
  Eigen::Vector3d e_W_;       // cart direction
  Eigen::Vector3d a_W_;       // pole axis (the camera looks along it)
  Eigen::Vector3d p_P_tip_;
  double ground_z_ = 0.0;
  double pole_length_ = 1.0;  // pivot to tip, m: sets the camera target height
  std::unique_ptr<OsmesaContext> context_;
  std::unique_ptr<GlProgram> lit_program_;
  std::unique_ptr<GpuMesh> box_, cylinder_, sphere_, cone_;
  std::vector<std::unique_ptr<GpuMesh>> mesh_files_;  // one per mesh file (and scale) drawn
  // [link][visual]: a mesh visual's uploaded file (null for primitives), and every visual's
  // bounding-box corners in the link frame (ground height, cart size).
  std::vector<std::vector<const GpuMesh*>> visual_meshes_;
  std::vector<std::vector<std::vector<Eigen::Vector3d>>> visual_points_;
  std::unique_ptr<GlProgram> grid_program_;
  unsigned grid_vertex_array_ = 0;
  unsigned grid_vertex_buffer_ = 0;
  int grid_vertex_count_ = 0;
  std::unique_ptr<HudText> hud_font_;
  std::unique_ptr<HudText> label_font_;
};

}  // namespace cartpole
