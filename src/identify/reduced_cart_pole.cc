#include "src/identify/reduced_cart_pole.h"

#include "src/model/cart_pole_geometry.h"

namespace cartpole::identify {

ReducedGeometry reduced_geometry(const ModelDescription& base, double gravity) {
  const ParameterValues v = model_parameter_values(base);
  // The plant's own reduction (AnalyticPlant's geometry), of the composite bodies.
  const CartPoleGeometry g = geometry_from_model(base);
  const Eigen::Vector3d& a = g.a_W;
  const Eigen::Vector3d& e = g.e_W;
  const Eigen::Vector3d gravity_W(0.0, 0.0, -gravity);
  const auto perpendicular = [&](const Eigen::Vector3d& r) -> Eigen::Vector3d { return r - a * a.dot(r); };
  const Eigen::Vector3d r0 = perpendicular(g.R_W_pole0 * g.p_P_com);
  const Eigen::Vector3d S = g.pole_mass * r0;
  // The pole joint's child link alone: pole.com scales its COM, so its share of S is m·l along
  // the direction of its COM off the axis.
  const Inertial& child = *base.pole().inertial;
  const Eigen::Vector3d axis = base.pole_joint_description().axis.normalized();
  const Eigen::Vector3d u = perpendicular(g.R_W_pole0 * (child.com - axis * axis.dot(child.com))).normalized();
  const double M = at(v, ParameterKey::cart_mass), m = at(v, ParameterKey::pole_mass), l = at(v, ParameterKey::pole_com),
               J = at(v, ParameterKey::pole_inertia);
  const Eigen::Vector3d S_welded = S - m * l * u;
  ReducedGeometry r;
  r.mass_offset = (g.cart_mass + g.pole_mass) - M - m;
  r.inertia_offset = (g.pole_inertia_about_axis_at_com() + g.pole_mass * r0.squaredNorm()) - J - m * l * l;
  r.P_per_ml = e.dot(u);
  r.P_offset = e.dot(S_welded);
  r.Q_per_ml = e.dot(a.cross(u));
  r.Q_offset = e.dot(a.cross(S_welded));
  r.G1_per_ml = gravity_W.dot(u);
  r.G1_offset = gravity_W.dot(S_welded);
  r.G2_per_ml = gravity_W.dot(a.cross(u));
  r.G2_offset = gravity_W.dot(a.cross(S_welded));
  r.gravity_along_rail = gravity_W.dot(e);
  return r;
}

}  // namespace cartpole::identify
