#include "src/scenario/controller_nominal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/model/cart_pole_geometry.h"
#include "cartpole/model/urdf_loader.h"

namespace cartpole {

NominalCartPole nominal_from_model(const ModelDescription& model, double gravity) {
  const CartPoleGeometry g = geometry_from_model(model);
  const Eigen::Vector3d r = g.r_W_com(0.0);
  const Eigen::Vector3d w = g.a_W.cross(r);
  const Eigen::Vector3d r_perp = r - g.a_W * g.a_W.dot(r);
  const double m = g.pole_mass;
  const double l = g.e_W.dot(w);  // M12 / m; > 0: a_W is signed so that +θ leans toward +e_W
  NominalCartPole n;
  n.cart_mass = g.cart_mass;  // M11 − m
  n.pole_mass = m;
  n.pole_com_distance = l;
  // M22 − m l² = J + m(|r⊥|² − l²), written so that a planar model (|r⊥| = l) gives J itself; the
  // difference is >= 0 (l is |r⊥| times a cosine), so a negative value is rounding only.
  n.pole_inertia_com = std::max(0.0, g.pole_inertia_about_axis_at_com() + m * (r_perp.squaredNorm() - l * l));
  // K = m gravity r⊥_z = m g' l: g' = gravity (r⊥_z / l), exactly gravity when r⊥_z = l.
  n.gravity = gravity * (r_perp.z() / l);
  return n;
}

const std::vector<NominalParameter>& nominal_parameters() {
  static const std::vector<NominalParameter> parameters = {
      {"cart_mass", "kg", &NominalCartPole::cart_mass},
      {"pole_mass", "kg", &NominalCartPole::pole_mass},
      {"pole_com_distance", "m", &NominalCartPole::pole_com_distance},
      {"pole_inertia_com", "kg m^2", &NominalCartPole::pole_inertia_com},
      {"gravity", "m/s^2", &NominalCartPole::gravity},
  };
  return parameters;
}

bool NominalReport::matches_plant() const {
  return std::all_of(differences.begin(), differences.end(),
                     [](const NominalDifference& d) { return d.difference == 0.0; });
}

std::vector<std::string> NominalReport::summary_lines() const {
  std::vector<std::string> lines;
  for (const NominalDifference& d : differences) {
    std::string line = d.name + " " + format_audit_number(d.nominal) + " " + d.unit;
    if (d.difference == 0.0) {
      line += " (= plant)";
    } else {
      line += " (plant " + format_audit_number(d.plant) + " " + d.unit;
      if (d.relative) {
        char percent[32];
        std::snprintf(percent, sizeof percent, "%+.6g%%", 100.0 * *d.relative);
        line += std::string(", ") + percent;
      }
      line += ")";
    }
    lines.push_back(line);
  }
  return lines;
}

NominalReport make_nominal_report(std::string source, const NominalCartPole& nominal, const NominalCartPole& plant) {
  NominalReport report;
  report.used = true;
  report.source = std::move(source);
  report.nominal = nominal;
  report.plant = plant;
  for (const NominalParameter& p : nominal_parameters()) {
    NominalDifference d;
    d.name = p.name;
    d.unit = p.unit;
    d.nominal = nominal.*p.member;
    d.plant = plant.*p.member;
    d.difference = d.nominal - d.plant;
    if (d.plant != 0.0) d.relative = d.difference / std::abs(d.plant);
    report.differences.push_back(d);
  }
  return report;
}

NominalReport resolve_controller_nominal(const ModelDescription& model, double gravity, const NominalRequest& request) {
  const NominalCartPole plant = nominal_from_model(model, gravity);
  NominalCartPole nominal = plant;
  std::string source = "model";
  if (request.urdf) {
    if (request.recorded_source) {
      throw Error(request.source_where, "a recorded source goes with the five values alone, not with a nominal urdf");
    }
    ModelDescription other;
    try {
      other = request.load_urdf ? request.load_urdf(*request.urdf) : load_model(*request.urdf);
    } catch (const Error& e) {
      throw Error(request.urdf_where, std::string("the nominal URDF: ") + e.what());
    }
    nominal = nominal_from_model(other, gravity);
    source = "urdf " + *request.urdf;
  }
  std::vector<std::string> given;
  for (const NominalParameter& p : nominal_parameters()) {
    for (const NominalRequest::Value& v : request.values) {
      if (v.name == p.name) {
        nominal.*p.member = v.value;
        given.push_back(v.name);
      }
    }
  }
  if (!given.empty()) source = request.urdf ? source + " + controller.nominal" : "controller.nominal";
  if (request.recorded_source) {
    const std::string& recorded = *request.recorded_source;
    if (given.size() != nominal_parameters().size()) {
      throw Error(request.source_where,
                  "a recorded source (as a run's scenario.yaml writes it) needs all five "
                  "values beside it: cart_mass, pole_mass, pole_com_distance, pole_inertia_com, gravity; remove "
                  "source to take the missing ones from the model");
    }
    if (recorded == "model") {
      // "model" means: this is what the model gives. It must still be true (a model_overrides or
      // gravity change since would otherwise leave a stale nominal labelled as the model's).
      for (const NominalParameter& p : nominal_parameters()) {
        if (nominal.*p.member == plant.*p.member) continue;
        for (const NominalRequest::Value& v : request.values) {
          if (v.name != p.name) continue;
          throw Error(v.where, format_double(v.value) + " " + p.unit + " differs from the model's " +
                      format_double(plant.*p.member) + " " + p.unit + " but source says 'model': remove " +
                      "controller.nominal to follow the model, or remove source to keep these values on purpose");
        }
      }
    } else if (recorded != "controller.nominal" && recorded.rfind("urdf ", 0) != 0) {
      throw Error(request.source_where,
                  "expected model, controller.nominal or urdf <path> (the sources a run records), got '" + recorded + "'");
    }
    source = recorded;
  }
  try {
    validate_nominal(nominal);
  } catch (const Error& e) {
    // validate_nominal names the field (key "controller.<field>"): said at the value's line when
    // the scenario gave it.
    for (const NominalRequest::Value& v : request.values) {
      if (e.location() && e.location()->key == "controller." + v.name) throw e.at(v.where);
    }
    throw Error(request.where, "the nominal from " + source + ": " + e.what());
  }
  NominalReport report = make_nominal_report(source, nominal, plant);
  report.urdf = request.urdf.value_or("");
  report.given = given;
  return report;
}

}  // namespace cartpole
