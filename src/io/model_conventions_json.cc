#include "src/io/model_conventions_json.h"

#include "src/model/cart_pole_geometry.h"

namespace cartpole {
namespace {

nlohmann::ordered_json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::ordered_json joint_json(const Joint& joint, const char* damping_unit, const char* friction_unit) {
  return {{"name", joint.name},
          {"damping", joint.damping},
          {"damping_unit", damping_unit},
          {"friction", joint.friction},
          {"friction_unit", friction_unit}};
}

}  // namespace

void record_model_conventions(const ModelDescription& model, nlohmann::ordered_json& run_json) {
  const CartPoleGeometry g = geometry_from_model(model);
  run_json["model_conventions"] = {
      {"x", "cart joint coordinate along cart_direction_world, m"},
      {"theta", "pole angle from upright, rad; > 0 leans the pole toward +cart_direction_world"},
      {"cart_direction_world", vector_json(g.e_W)},
      {"pole_axis_world", vector_json(g.a_W)},  // signed: +theta is a right-handed turn about it
      {"upright_joint_angle", model.pole_angle.upright_joint_angle},
      {"theta_sign", model.pole_angle.theta_sign},
      {"pole_joint_angle", "upright_joint_angle + theta_sign * theta, rad"}};
  run_json["joint_dynamics"] = {
      {"cart_joint", joint_json(model.cart_joint_description(), "N*s/m", "N")},
      {"pole_joint", joint_json(model.pole_joint_description(), "N*m*s/rad", "N*m")},
      {"model", "viscous damping -b*qdot and Coulomb friction with stick-slip, in both plants"}};
}

}  // namespace cartpole
