// SceneRenderer's drawing of everything but the model's own visuals: the ground grid, the track
// with its ticks, the force and disturbance arrows with their labels, and the HUD.
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "src/model/cart_pole_geometry.h"
#include "render/osmesa_context.h"
#include "render/scene_renderer.h"
#include "render/gl_program.h"
#include "render/hud_text.h"
#include "render/primitive_meshes.h"
#include "render/scene_style.h"

namespace cartpole {

using namespace scene;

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


}  // namespace cartpole
