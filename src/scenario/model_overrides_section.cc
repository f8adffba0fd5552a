#include "src/scenario/scenario_sections.h"

namespace cartpole {

// model_overrides: {links: {<link>: {mass, com, inertia: {ixx ...}}}, joints: {<joint>: {damping,
// friction}}}. Reads and records; apply_model_overrides() validates against the model.
ModelOverrides read_model_overrides(YamlReader& root) {
  ModelOverrides overrides;
  overrides.where = root.where("model_overrides");
  YamlReader section = root.mapping("model_overrides");
  section.require_known_keys({"links", "joints"});
  if (section.has("links")) {
    YamlReader links = section.mapping("links");
    for (const auto& entry : links.take_remaining()) {
      const std::string& name = entry.first;
      YamlReader l = links.mapping(name);
      l.require_known_keys({"mass", "com", "inertia"});
      LinkOverride o;
      o.link = name;
      o.where = links.where(name);
      if (l.has("mass")) {
        o.mass = given_finite_number(l, "mass", Domain::non_negative, "kg");
        o.mass_where = l.where("mass");
      }
      if (l.has("com")) {
        o.com = l.vector3("com", std::nullopt, "m");
        o.com_where = l.where("com");
      }
      if (l.has("inertia")) {
        YamlReader inertia = l.mapping("inertia");
        const std::vector<std::string> entries = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
        inertia.require_known_keys(entries);
        for (const std::string& key : entries) {
          if (!inertia.has(key)) continue;
          o.inertia.push_back({key, given_finite_number(inertia, key, Domain::any, "kg m^2"), inertia.where(key)});
        }
        if (o.inertia.empty()) l.fail("inertia", "expected at least one of ixx, ixy, ixz, iyy, iyz, izz");
      }
      if (!o.mass && !o.com && o.inertia.empty()) links.fail(name, "expected at least one of mass, com, inertia");
      overrides.links.push_back(o);
    }
  }
  if (section.has("joints")) {
    YamlReader joints = section.mapping("joints");
    for (const auto& entry : joints.take_remaining()) {
      const std::string& name = entry.first;
      YamlReader j = joints.mapping(name);
      j.require_known_keys({"damping", "friction"});
      JointOverride o;
      o.joint = name;
      o.where = joints.where(name);
      if (j.has("damping")) {
        o.damping = given_finite_number(j, "damping", Domain::non_negative, "N s/m or N m s/rad");
        o.damping_where = j.where("damping");
      }
      if (j.has("friction")) {
        o.friction = given_finite_number(j, "friction", Domain::non_negative, "N or N m");
        o.friction_where = j.where("friction");
      }
      if (!o.damping && !o.friction) joints.fail(name, "expected at least one of damping, friction");
      overrides.joints.push_back(o);
    }
  }
  if (overrides.empty()) root.fail("model_overrides", "expected links and/or joints to override, got none");
  return overrides;
}

}  // namespace cartpole
