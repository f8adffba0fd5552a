#include "src/identify/identification_parameters.h"

#include <cmath>
#include <limits>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"

namespace cartpole::identify {
namespace {

constexpr double kNoBound = -std::numeric_limits<double>::infinity();

const Inertial& inertial_of(const ModelDescription& model, int link, const char* role) {
  const Link& l = model.links.at(static_cast<size_t>(link));
  if (!l.inertial) throw Error(model.source_path + ": the " + role + " link '" + l.name + "' has no <inertial> to identify");
  return *l.inertial;
}

// The pole COM's component perpendicular to the pole axis, in the pole link frame.
Eigen::Vector3d com_off_axis(const ModelDescription& model, const Inertial& pole) {
  const Eigen::Vector3d axis = model.pole_joint_description().axis.normalized();
  return pole.com - axis * axis.dot(pole.com);
}

double inertia_about_axis(const ModelDescription& model, const Inertial& pole) {
  const Eigen::Vector3d axis = model.pole_joint_description().axis.normalized();
  return axis.dot(pole.inertia_com * axis);
}

}  // namespace

const std::array<ParameterInfo, kParameterCount>& parameter_table() {
  static const std::array<ParameterInfo, kParameterCount> table = {{
      {ParameterKey::cart_mass, "cart.mass", "kg", 0.0, 1.0, "mass of the cart link"},
      {ParameterKey::pole_mass, "pole.mass", "kg", 0.0, 0.1, "mass of the pole link"},
      {ParameterKey::pole_com, "pole.com", "m", 0.0, 0.1, "distance of the pole COM from the pole axis"},
      {ParameterKey::pole_inertia, "pole.inertia", "kg·m²", 0.0, 0.01, "pole inertia about the axis through its COM"},
      {ParameterKey::cart_damping, "cart.damping", "N·s/m", 0.0, 0.1, "viscous damping of the cart joint"},
      {ParameterKey::pole_damping, "pole.damping", "N·m·s/rad", 0.0, 0.001, "viscous damping of the pole joint"},
      {ParameterKey::cart_friction, "cart.friction", "N", 0.0, 0.1, "Coulomb friction of the cart joint"},
      {ParameterKey::pole_friction, "pole.friction", "N·m", 0.0, 0.001, "Coulomb friction of the pole joint"},
      {ParameterKey::actuator_gain, "actuator.gain", "1", 0.0, 1.0, "applied force / commanded force"},
      {ParameterKey::sensor_theta_offset, "sensor.theta_offset", "rad", kNoBound, 0.01, "measured θ − true θ"},
  }};
  return table;
}

const ParameterInfo& info(ParameterKey key) { return parameter_table()[static_cast<size_t>(key)]; }

ParameterKey parameter_key(const std::string& name, const std::string& where) {
  std::vector<std::string> names;
  for (const ParameterInfo& p : parameter_table()) {
    if (name == p.name) return p.key;
    names.push_back(p.name);
  }
  names.emplace_back(kDelayKey);
  throw Error(SourceLocation{.key = where}, "unknown parameter '" + name + "'", did_you_mean_hint(name, names),
              "; the parameters are " + join(names, ", "));
}

bool is_mass_property(ParameterKey key) {
  return key == ParameterKey::cart_mass || key == ParameterKey::pole_mass || key == ParameterKey::pole_com ||
         key == ParameterKey::pole_inertia;
}

ParameterValues model_parameter_values(const ModelDescription& model) {
  ParameterValues v{};
  const Inertial& cart = inertial_of(model, model.cart_link, "cart");
  const Inertial& pole = inertial_of(model, model.pole_link, "pole");
  at(v, ParameterKey::cart_mass) = cart.mass;
  at(v, ParameterKey::pole_mass) = pole.mass;
  at(v, ParameterKey::pole_com) = com_off_axis(model, pole).norm();
  at(v, ParameterKey::pole_inertia) = inertia_about_axis(model, pole);
  if (!(at(v, ParameterKey::pole_com) > 0.0)) {
    throw Error(model.source_path + ": the pole link '" + model.pole().name +
                "' has its COM on the pole axis: pole.com has no direction to scale");
  }
  if (!(at(v, ParameterKey::pole_inertia) > 0.0)) {
    throw Error(model.source_path + ": the pole link '" + model.pole().name +
                "' has no inertia about the pole axis: pole.inertia has no tensor to scale");
  }
  at(v, ParameterKey::cart_damping) = model.cart_joint_description().damping;
  at(v, ParameterKey::pole_damping) = model.pole_joint_description().damping;
  at(v, ParameterKey::cart_friction) = model.cart_joint_description().friction;
  at(v, ParameterKey::pole_friction) = model.pole_joint_description().friction;
  at(v, ParameterKey::actuator_gain) = 1.0;
  at(v, ParameterKey::sensor_theta_offset) = 0.0;
  return v;
}

ModelOverrides overrides_for(const ModelDescription& base, const ParameterValues& values,
                             const std::vector<ParameterKey>& keys) {
  const ParameterValues own = model_parameter_values(base);
  const Inertial& pole = *base.pole().inertial;
  ModelOverrides o;
  o.where = "cartpole identify";
  LinkOverride cart_link{base.cart().name, o.where, {}, o.where, {}, o.where, {}};
  LinkOverride pole_link{base.pole().name, o.where, {}, o.where, {}, o.where, {}};
  JointOverride cart_joint{base.cart_joint_description().name, o.where, {}, o.where, {}, o.where};
  JointOverride pole_joint{base.pole_joint_description().name, o.where, {}, o.where, {}, o.where};
  for (ParameterKey key : keys) {
    const double value = at(values, key);
    switch (key) {
      case ParameterKey::cart_mass: cart_link.mass = value; break;
      case ParameterKey::pole_mass: pole_link.mass = value; break;
      case ParameterKey::pole_com: {
        // Scaled as a whole: the part along the axis does not enter the dynamics.
        pole_link.com = pole.com * (value / at(own, ParameterKey::pole_com));
        break;
      }
      case ParameterKey::pole_inertia: {
        const Eigen::Matrix3d I = pole.inertia_com * (value / at(own, ParameterKey::pole_inertia));
        static const char* const names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
        static const int rows[6] = {0, 0, 0, 1, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 2};
        for (int e = 0; e < 6; ++e) pole_link.inertia.push_back({names[e], I(rows[e], cols[e]), o.where});
        break;
      }
      case ParameterKey::cart_damping: cart_joint.damping = value; break;
      case ParameterKey::pole_damping: pole_joint.damping = value; break;
      case ParameterKey::cart_friction: cart_joint.friction = value; break;
      case ParameterKey::pole_friction: pole_joint.friction = value; break;
      case ParameterKey::actuator_gain:
      case ParameterKey::sensor_theta_offset: break;
    }
  }
  if (cart_link.mass) o.links.push_back(cart_link);
  if (pole_link.mass || pole_link.com || !pole_link.inertia.empty()) o.links.push_back(pole_link);
  if (cart_joint.damping || cart_joint.friction) o.joints.push_back(cart_joint);
  if (pole_joint.damping || pole_joint.friction) o.joints.push_back(pole_joint);
  return o;
}

ModelDescription model_with(const ModelDescription& base, const ParameterValues& values) {
  static const std::vector<ParameterKey> model_keys = {
      ParameterKey::cart_mass,    ParameterKey::pole_mass,    ParameterKey::pole_com,      ParameterKey::pole_inertia,
      ParameterKey::cart_damping, ParameterKey::pole_damping, ParameterKey::cart_friction, ParameterKey::pole_friction};
  ModelDescription model = base;
  apply_model_overrides(model, overrides_for(base, values, model_keys));
  return model;
}

ModelDescription model_with_mass_properties(const ModelDescription& base, const ParameterValues& values) {
  static const std::vector<ParameterKey> mass_keys = {ParameterKey::cart_mass, ParameterKey::pole_mass, ParameterKey::pole_com,
                                                      ParameterKey::pole_inertia};
  ModelDescription model = base;
  apply_model_overrides(model, overrides_for(base, values, mass_keys));
  return model;
}

}  // namespace cartpole::identify
