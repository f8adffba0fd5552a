// Scenario model_overrides: changes to a loaded model's mass properties and joint dynamics by
// link and joint name (docs/models.md), validated like the URDF itself, after which the cart-pole
// is derived again (derive_cart_pole()). The scenario reader fills ModelOverrides from YAML and
// gives every value its `where` ("file:line: model_overrides.links.pole.mass", or
// "file: --set model_overrides.links.pole.mass"), so every error names the scenario line.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/model/model_description.h"

namespace cartpole {

// One inertia entry of a link override: "ixx", "ixy", "ixz", "iyy", "iyz" or "izz", in the link
// frame about the COM (a URDF <inertia> with identity rpy), kg·m².
struct InertiaEntryOverride {
  std::string name;
  double value = 0.0;
  std::string where;
};

struct LinkOverride {
  std::string link;   // the link's name in the model
  std::string where;  // of the link's entry: "file:line: model_overrides.links.pole"
  std::optional<double> mass;          // kg, finite >= 0
  std::string mass_where;
  std::optional<Eigen::Vector3d> com;  // m, the COM in the link frame
  std::string com_where;
  // Entries not given keep the link's own (link-frame) values; the result must be symmetric
  // positive semi-definite and satisfy the triangle inequality (when the link has mass).
  std::vector<InertiaEntryOverride> inertia;
};

struct JointOverride {
  std::string joint;
  std::string where;
  std::optional<double> damping;  // N·s/m or N·m·s/rad, finite >= 0
  std::string damping_where;
  std::optional<double> friction;  // N or N·m, finite >= 0
  std::string friction_where;
};

struct ModelOverrides {
  std::string where;  // of the section: "file:line: model_overrides"
  std::vector<LinkOverride> links;
  std::vector<JointOverride> joints;
  bool empty() const { return links.empty() && joints.empty(); }
};

// One value the overrides changed, for the audit: subject "link" or "joint", its name, the
// quantity ("mass", "com", "inertia ixx", "damping", "friction") and the values before and after.
struct ModelOverrideChange {
  std::string subject;
  std::string name;
  std::string quantity;
  std::string before;  // format_audit_number text; "0 0 0.5" for the COM
  std::string after;
  std::string unit;    // "kg", "m", "kg·m²", "N·s/m", "N·m·s/rad", "N", "N·m"
  // "link 'pole' mass 0.2 -> 0.3 kg (model_overrides)"
  std::string audit_line() const;
};

// Applies the overrides to `model` in order and derives the cart-pole again. Throws
// cartpole::Error starting with the offending value's `where`: an unknown link or joint (listing
// the model's names, with a "did you mean"), a base-chain link (its mass never moves), a mass or
// damping or friction that is negative or not finite, a COM or inertia entry that is not finite, an
// inertia that is not positive semi-definite or breaks the triangle inequality, COM or inertia
// given for a link without mass, damping or friction on a fixed joint; and whatever
// derive_cart_pole() refuses in the overridden model, as "<where>: after model_overrides: ...".
// Returns what changed, in order (values equal to the model's are still listed).
std::vector<ModelOverrideChange> apply_model_overrides(ModelDescription& model, const ModelOverrides& overrides);

// The audit lines of apply_model_overrides()'s result, one per change.
std::vector<std::string> model_override_audit_lines(const std::vector<ModelOverrideChange>& changes);

}  // namespace cartpole
