// How the renderer draws one disturbance while it acts. The disturbance kind decides (it knows
// what it does to the plant); the renderer only reads this, so it needs no plant or engine.
#pragma once

#include <array>
#include <string>

namespace cartpole {

struct DisturbanceDrawing {
  enum class Anchor {
    pole_tip_tangent,  // a torque about the pole axis, drawn as the tangential push it gives the tip
    cart_axis,         // a force along the cart's axis, drawn beside the cart
    link_point,        // a force at `point` on `link` along `direction`, drawn pushing at the point
  };
  Anchor anchor = Anchor::pole_tip_tangent;
  std::string label;                       // as in telemetry (dist_<label>) and the HUD
  int link = -1;                           // link_point: the model's link index
  std::array<double, 3> point{};           // m, link_point
  bool point_in_world = false;             // else in the link frame
  std::array<double, 3> direction{};       // link_point: the force's direction (any length)
  bool direction_in_world = true;          // else in the link frame
};

}  // namespace cartpole
