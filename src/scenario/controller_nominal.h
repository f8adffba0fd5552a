// The nominal plant of a model-based controller (ControllerType::uses_nominal, e.g. LQR), resolved
// in one place, resolve_controller_nominal(): by default it is the scenario's model (after
// model_overrides) at the scenario's gravity, reduced exactly by nominal_from_model(); a
// `controller.nominal` block (values, and/or a nominal `urdf`) sets another one on purpose, which
// is the model-mismatch experiment (docs/models.md). The NominalReport says what was used, where it
// came from and how it differs from the plant; it is Scenario::nominal.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/controllers/baselines/cart_pole_linear_model.h"
#include "cartpole/core/error.h"
#include "cartpole/model/model_description.h"

namespace cartpole {

// The NominalCartPole whose linearize_upright() is the model's linearization about upright (θ = 0,
// θ̇ = 0, world gravity (0, 0, −gravity)), exactly. With CartPoleGeometry g of the model,
// r = g.r_W_com(0), w = a_W × r, r⊥ = r − a_W (a_W·r), J the pole inertia about a_W at its COM:
//   M11 = M + m, M12 = m (e_W·w), M22 = J + m|r⊥|², K = d(m g·w)/dθ = m gravity r⊥_z, and
//   cart_mass = M, pole_mass = m, pole_com_distance l = e_W·w, pole_inertia_com = J + m(|r⊥|² − l²),
//   gravity = gravity r⊥_z / l (so m g' l = K).
// For models/cartpole.urdf this is Table 1 (0.5, 0.2, 0.5, 0.2/12, 9.8) to the last bit. Joint
// damping and friction are not part of it (NominalCartPole has none).
NominalCartPole nominal_from_model(const ModelDescription& model, double gravity);

// The five nominal parameters: scenario key, unit and member, in NominalCartPole order.
struct NominalParameter {
  const char* name;  // "cart_mass", "pole_mass", "pole_com_distance", "pole_inertia_com", "gravity"
  const char* unit;  // "kg", "kg", "m", "kg m^2", "m/s^2"
  double NominalCartPole::*member;
};
const std::vector<NominalParameter>& nominal_parameters();

struct NominalDifference {
  std::string name;  // a NominalParameter name
  std::string unit;
  double nominal = 0.0;  // what the controller designs on
  double plant = 0.0;    // nominal_from_model(scenario model, scenario gravity)
  double difference = 0.0;           // nominal − plant
  std::optional<double> relative;    // (nominal − plant) / |plant|; absent when plant is 0
};

struct NominalReport {
  bool used = false;  // false: the controller designs on no nominal (pd, pct_rbfn, ...); rest empty
  // "model" (the default), "controller.nominal" (values given, the rest from the model),
  // "urdf <absolute path>", "urdf <absolute path> + controller.nominal" (values given on top).
  std::string source;
  std::string urdf;                // absolute path of the nominal URDF, or empty
  std::vector<std::string> given;  // parameters the scenario set on purpose, in NominalCartPole order
  NominalCartPole nominal;         // what the controller designs on
  NominalCartPole plant;           // the plant's own: nominal_from_model(model, gravity)
  std::vector<NominalDifference> differences;  // all five, NominalCartPole order

  bool matches_plant() const;  // every difference exactly zero
  // One line per parameter: "pole_mass 0.2 kg (plant 0.3 kg, -33.3333%)", "gravity 9.8 m/s^2 (= plant)".
  std::vector<std::string> summary_lines() const;
};

// What the scenario's controller section asks for (the scenario reader fills it; each `where` is
// the place of that key: file, line and "controller.nominal.<key>", or "--set ...").
struct NominalRequest {
  struct Value {
    std::string name;  // a NominalParameter name
    double value = 0.0;
    SourceLocation where;
  };
  SourceLocation where;              // of the section, for errors about the nominal as a whole
  std::optional<std::string> urdf;   // absolute path of a nominal URDF
  SourceLocation urdf_where;
  // Loads the nominal URDF (a compiled scenario reads each file once); empty: load_model().
  std::function<ModelDescription(const std::string& path)> load_urdf;
  // `source` as a run's resolved scenario.yaml records it (with all five values): kept as the
  // report's source; "model" also requires the values to equal the model's.
  std::optional<std::string> recorded_source;
  SourceLocation source_where;
  std::vector<Value> values;  // each name at most once
};

// THE place a nominal is resolved: base = nominal_from_model(urdf model or `model`, gravity), then
// the given values replace their parameters; validated (validate_nominal()). Throws
// cartpole::Error naming the value's `where`.
NominalReport resolve_controller_nominal(const ModelDescription& model, double gravity, const NominalRequest& request);

// A report comparing `nominal` with `plant` (fills differences).
NominalReport make_nominal_report(std::string source, const NominalCartPole& nominal, const NominalCartPole& plant);

}  // namespace cartpole
