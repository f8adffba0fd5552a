#include "src/model/model_overrides.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"
#include "src/core/number_format.h"

namespace cartpole {
namespace {

// The URDF loader's tolerance (urdf_loader.cc): principal moments may sit on the triangle
// inequality up to the rounding of decimals.
constexpr double kTriangleInequalityRelativeTolerance = 1e-9;

std::string vector_text(const Eigen::Vector3d& v) {
  return format_audit_number(v.x()) + " " + format_audit_number(v.y()) + " " + format_audit_number(v.z());
}

std::string model_text(const ModelDescription& model) {
  return model.source_path.empty() ? "model '" + model.name + "'" : model.source_path;
}

[[noreturn]] void fail(const std::string& where, const std::string& message) { throw Error(where + ": " + message); }

void require_finite_non_negative(const std::string& where, double value, const std::string& what,
                                 const std::string& unit) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    fail(where, what + " must be a finite number >= 0 [" + unit + "] (got " + format_double(value) + ")");
  }
}

// The URDF loader's inertia checks, on the link-frame inertia about the COM.
void check_inertia(const std::string& where, const std::string& link, const Eigen::Matrix3d& I) {
  if (!I.allFinite()) fail(where, "link '" + link + "': inertia entries must be finite");
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const std::string found = "principal moments " + vector_text(moments) + " kg·m² from ixx=" +
                            format_audit_number(I(0, 0)) + " ixy=" + format_audit_number(I(0, 1)) +
                            " ixz=" + format_audit_number(I(0, 2)) + " iyy=" + format_audit_number(I(1, 1)) +
                            " iyz=" + format_audit_number(I(1, 2)) + " izz=" + format_audit_number(I(2, 2));
  const double largest = std::max(std::abs(moments(2)), 1e-300);
  if (!(moments(0) >= -kTriangleInequalityRelativeTolerance * largest)) {
    fail(where, "link '" + link + "': inertia must be symmetric positive semi-definite (got " + found + ")");
  }
  if (moments(0) + moments(1) < moments(2) * (1.0 - kTriangleInequalityRelativeTolerance)) {
    fail(where, "link '" + link + "': principal moments must satisfy the triangle inequality I1 + I2 >= I3 (got " +
                    found + ")");
  }
}

// (row, column) of an inertia entry name, or (-1, -1).
std::pair<int, int> inertia_entry(const std::string& name) {
  static const char* const names[3][3] = {{"ixx", "ixy", "ixz"}, {"ixy", "iyy", "iyz"}, {"ixz", "iyz", "izz"}};
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      if (name == names[i][j]) return {i, j};
    }
  }
  return {-1, -1};
}

void apply_link(ModelDescription& model, const LinkOverride& o, std::vector<ModelOverrideChange>& changes) {
  const int index = model.find_link(o.link);
  if (index < 0) {
    std::vector<std::string> names;
    for (const Link& link : model.links) names.push_back(link.name);
    fail(o.where, "no link '" + o.link + "' in " + model_text(model) + did_you_mean(o.link, names) +
                      "; its links: " + join(names, ", "));
  }
  Link& link = model.links[static_cast<size_t>(index)];
  if (model.body_of_link(index) == model.base_link) {
    fail(o.where, "link '" + o.link + "' is part of the fixed base: its mass properties never enter the dynamics "
                  "(override the cart, the pole or a link welded to them)");
  }
  const Inertial before = link.inertial.value_or(Inertial{});
  Inertial after = before;
  if (o.mass) {
    require_finite_non_negative(o.mass_where, *o.mass, "link '" + o.link + "': mass", "kg");
    after.mass = *o.mass;
  }
  if (o.com) {
    if (!o.com->allFinite()) fail(o.com_where, "link '" + o.link + "': com entries must be finite");
    after.com = *o.com;
  }
  for (const InertiaEntryOverride& entry : o.inertia) {
    const auto [i, j] = inertia_entry(entry.name);
    if (i < 0) {
      fail(entry.where, "unknown inertia entry" +
                            did_you_mean(entry.name, {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) +
                            "; expected ixx, ixy, ixz, iyy, iyz, izz");
    }
    if (!std::isfinite(entry.value)) {
      fail(entry.where, "link '" + o.link + "': " + entry.name + " must be a finite number [kg·m²] (got " +
                            format_double(entry.value) + ")");
    }
    after.inertia_com(i, j) = entry.value;
    after.inertia_com(j, i) = entry.value;
  }
  if (!link.inertial && !o.mass) {
    fail(o.com ? o.com_where : o.inertia.front().where,
         "link '" + o.link + "' has no <inertial>: give its mass too (a COM or inertia without mass changes nothing)");
  }
  if (after.mass > 0.0) {
    check_inertia(!o.inertia.empty() ? o.inertia.front().where : (o.mass ? o.mass_where : o.where), o.link,
                  after.inertia_com);
  }
  link.inertial = after;
  if (o.mass) changes.push_back({"link", o.link, "mass", format_audit_number(before.mass), format_audit_number(after.mass), "kg"});
  if (o.com) changes.push_back({"link", o.link, "com", vector_text(before.com), vector_text(after.com), "m"});
  for (const InertiaEntryOverride& entry : o.inertia) {
    const auto [i, j] = inertia_entry(entry.name);
    changes.push_back({"link", o.link, "inertia " + entry.name, format_audit_number(before.inertia_com(i, j)),
                       format_audit_number(after.inertia_com(i, j)), "kg·m²"});
  }
}

int find_joint(const ModelDescription& model, const std::string& name) {
  for (size_t j = 0; j < model.joints.size(); ++j) {
    if (model.joints[j].name == name) return static_cast<int>(j);
  }
  return -1;
}

void apply_joint(ModelDescription& model, const JointOverride& o, std::vector<ModelOverrideChange>& changes) {
  const int index = find_joint(model, o.joint);
  if (index < 0) {
    std::vector<std::string> names;
    for (const Joint& joint : model.joints) names.push_back(joint.name);
    fail(o.where, "no joint '" + o.joint + "' in " + model_text(model) + did_you_mean(o.joint, names) +
                      "; its joints: " + join(names, ", "));
  }
  Joint& joint = model.joints[static_cast<size_t>(index)];
  if (joint.type == JointType::fixed) {
    fail(o.where, "joint '" + o.joint + "' is fixed: it has no motion to damp or resist");
  }
  const bool prismatic = joint.type == JointType::prismatic;
  const std::string damping_unit = prismatic ? "N·s/m" : "N·m·s/rad";
  const std::string friction_unit = prismatic ? "N" : "N·m";
  if (o.damping) {
    require_finite_non_negative(o.damping_where, *o.damping, "joint '" + o.joint + "': damping", damping_unit);
    changes.push_back({"joint", o.joint, "damping", format_audit_number(joint.damping),
                       format_audit_number(*o.damping), damping_unit});
    joint.damping = *o.damping;
  }
  if (o.friction) {
    require_finite_non_negative(o.friction_where, *o.friction, "joint '" + o.joint + "': friction", friction_unit);
    changes.push_back({"joint", o.joint, "friction", format_audit_number(joint.friction),
                       format_audit_number(*o.friction), friction_unit});
    joint.friction = *o.friction;
  }
}

}  // namespace

std::string ModelOverrideChange::audit_line() const {
  return subject + " '" + name + "' " + quantity + " " + before + " -> " + after + " " + unit + " (model_overrides)";
}

std::vector<ModelOverrideChange> apply_model_overrides(ModelDescription& model, const ModelOverrides& overrides) {
  std::vector<ModelOverrideChange> changes;
  if (overrides.empty()) return changes;
  for (const LinkOverride& o : overrides.links) apply_link(model, o, changes);
  for (const JointOverride& o : overrides.joints) apply_joint(model, o, changes);
  try {
    derive_cart_pole(model);
  } catch (const Error& e) {
    throw Error(overrides.where + ": after model_overrides: " + e.what());
  }
  return changes;
}

std::vector<std::string> model_override_audit_lines(const std::vector<ModelOverrideChange>& changes) {
  std::vector<std::string> lines;
  for (const ModelOverrideChange& change : changes) lines.push_back(change.audit_line());
  return lines;
}

}  // namespace cartpole
