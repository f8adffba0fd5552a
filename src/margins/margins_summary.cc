// The table and summary.json of `cartpole margins` (margins_output.h); the page is margins_report.cc.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/core/number_format.h"
#include "src/margins/margins_output.h"

namespace cartpole {
namespace {

using Json = nlohmann::ordered_json;

std::string g(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

Json optional_number(const std::optional<double>& v) { return v && std::isfinite(*v) ? Json(*v) : Json(nullptr); }

std::string pad(const std::string& text, size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

Json loop_json(const PredictedMargins& p) {
  Json j;
  if (p.unavailable) {
    j["unavailable"] = *p.unavailable;
    return j;
  }
  const LoopMargins& m = p.margins;
  j["control_period_s"] = p.loop.period;
  j["gain_K"] = Json::array({p.gain[0], p.gain[1], p.gain[2], p.gain[3]});
  j["plant"] = {{"cart_mass", p.plant.cart_mass},
                {"pole_mass", p.plant.pole_mass},
                {"pole_com_distance", p.plant.pole_com_distance},
                {"pole_inertia_com", p.plant.pole_inertia_com},
                {"gravity", p.plant.gravity}};
  j["gain_margin_down"] = m.gain_down;
  j["gain_margin_up"] = optional_number(m.gain_up);
  j["phase_margin_deg"] = optional_number(m.phase_margin_deg);
  j["phase_crossover_rad_s"] = optional_number(m.phase_crossover);
  j["delay_margin_s"] = optional_number(m.delay_margin);
  j["disk_margin_alpha"] = m.disk_alpha;
  j["disk_gain_range"] = Json::array({m.disk_gain_low, std::isfinite(m.disk_gain_high) ? Json(m.disk_gain_high) : Json(nullptr)});
  j["disk_phase_deg"] = m.disk_phase_deg;
  j["frequency_points"] = m.frequency_points;
  j["assumptions_not_modelled"] = p.assumptions;
  return j;
}

}  // namespace

std::string margins_table(const MarginStudy* study, const RegionOfAttraction* region) {
  std::ostringstream out;
  if (study != nullptr) {
    const PredictedMargins& p = study->predicted;
    if (p.unavailable) {
      out << "predicted: none (" << *p.unavailable << ")\n";
    } else {
      const LoopMargins& m = p.margins;
      out << "predicted (linear loop at " << g(1.0 / p.loop.period) << " Hz): gain " << g(m.gain_down) << " .. "
          << (m.gain_up ? g(*m.gain_up) : "inf") << ", phase "
          << (m.phase_margin_deg ? g(*m.phase_margin_deg) + " deg" : "none") << ", delay "
          << (m.delay_margin ? g(*m.delay_margin) + " s" : "none") << ", disk alpha " << g(m.disk_alpha) << " (gain "
          << g(m.disk_gain_low) << " .. " << g(m.disk_gain_high) << ", phase +-" << g(m.disk_phase_deg) << " deg)\n";
    }
    out << pad("margin", 22) << pad("unit", 5) << pad("measured", 11) << pad("predicted", 11) << pad("tolerance", 11)
        << pad("agree", 6) << "runs\n";
    for (const MarginRow& row : study->rows) {
      const bool found = row.search.outcome == BoundaryOutcome::found;
      out << pad(row.knob.name, 22) << pad(row.knob.unit, 5)
          << pad(found ? g(row.search.boundary()) : to_string(row.search.outcome), 11)
          << pad(row.predicted ? g(*row.predicted) : "-", 11) << pad(g(row.tolerance), 11)
          << pad(row.agrees ? (*row.agrees ? "yes" : "NO") : "-", 6) << row.runs.size() << "\n";
      if (!found) out << "    " << row.search.message << "\n";
      for (const std::string& v : row.violations) out << "    " << v << "\n";
    }
    if (const auto phase = phase_margin_from_measured_delay(*study)) {
      out << "phase margin from the measured delay at the predicted crossover: " << g(*phase) << " deg (predicted "
          << g(*study->predicted.margins.phase_margin_deg) << " deg)\n";
    }
    out << "runs: " << study->runs << " (pass criterion: " << to_string(study->criterion) << ")\n";
  }
  if (region != nullptr) {
    out << "region of attraction in (" << region->key_a << ", " << region->key_b << "): " << region->rays.size()
        << " rays, " << region->cells.size() << " pass-map points, " << region->runs << " runs";
    if (region->lyapunov) out << "; Lyapunov level c = " << g(region->lyapunov->level);
    out << "\n";
  }
  return out.str();
}

Json margins_summary_json(const MarginStudy* study, const RegionOfAttraction* region, const std::string& scenario_file,
                          const std::string& command) {
  Json j;
  j["scenario"] = scenario_file;
  j["command"] = command;
  if (study != nullptr) {
    j["scenario_name"] = study->scenario_name;
    j["pass_criterion"] = to_string(study->criterion);
    j["tolerance_fraction"] = study->tolerance_fraction;
    j["workers"] = study->workers;
    j["runs"] = study->runs;
    j["predicted"] = loop_json(study->predicted);
    Json rows = Json::array();
    for (const MarginRow& row : study->rows) {
      Json r;
      r["name"] = row.knob.name;
      r["unit"] = row.knob.unit;
      r["meaning"] = row.knob.meaning;
      r["bracket"] = Json::array({row.lower, row.upper});
      r["outcome"] = to_string(row.search.outcome);
      const bool found = row.search.outcome == BoundaryOutcome::found;
      r["measured"] = found ? Json(row.search.boundary()) : Json(nullptr);
      r["pass_value"] = found ? Json(row.search.pass_value) : Json(nullptr);
      r["fail_value"] = found ? Json(row.search.fail_value) : Json(nullptr);
      r["tolerance"] = row.tolerance;
      r["predicted"] = optional_number(row.predicted);
      r["predicted_note"] = row.predicted_note;
      r["agrees"] = row.agrees ? Json(*row.agrees) : Json(nullptr);
      r["violations"] = row.violations;
      if (!found) r["message"] = row.search.message;
      r["runs"] = row.runs.size();
      if (found) r["reproduce"] = {{"pass", row.pass_command}, {"fail", row.fail_command}};
      Json probes = Json::array();
      for (size_t i = 0; i < row.search.probes.size(); ++i) {
        const Probe& p = row.search.probes[i];
        probes.push_back({{"value", p.value}, {"passed", p.outcome.passed}, {"result", p.outcome.result}});
      }
      r["probes"] = probes;
      rows.push_back(r);
    }
    j["margins"] = rows;
    j["phase_margin_from_measured_delay_deg"] = optional_number(phase_margin_from_measured_delay(*study));
  }
  if (region != nullptr) {
    Json r;
    r["keys"] = Json::array({region->key_a, region->key_b});
    r["extent"] = Json::array({region->extent_a, region->extent_b});
    r["runs"] = region->runs;
    Json polygon = Json::array(), rays = Json::array();
    for (const RegionRay& ray : region->rays) {
      polygon.push_back(Json::array({ray.a, ray.b}));
      rays.push_back({{"angle", ray.angle},
                      {"radius", ray.radius},
                      {"outcome", to_string(ray.search.outcome)},
                      {"runs", ray.search.probes.size()}});
    }
    r["polygon"] = polygon;
    r["rays"] = rays;
    Json cells = Json::array();
    for (const RegionCell& c : region->cells) cells.push_back({{"point", Json::array({c.a, c.b})}, {"passed", c.passed}});
    r["pass_map"] = {{"grid", region->grid}, {"cells", cells}};
    if (region->lyapunov) {
      Json polygon_v = Json::array();
      const int a = initial_state_index(region->key_a), b = initial_state_index(region->key_b);
      for (const RegionRay& ray : region->rays) {
        const double da = region->extent_a * std::cos(ray.angle), db = region->extent_b * std::sin(ray.angle);
        const double radius = lyapunov_radius(*region->lyapunov, Eigen::Vector4d::Zero(), a, b, da, db);
        polygon_v.push_back(Json::array({radius * da, radius * db}));
      }
      r["lyapunov"] = {{"level", region->lyapunov->level},
                       {"directions", region->lyapunov->directions},
                       {"radii", region->lyapunov->radii},
                       {"polygon", polygon_v}};
    }
    j["region"] = r;
  }
  return j;
}

}  // namespace cartpole
