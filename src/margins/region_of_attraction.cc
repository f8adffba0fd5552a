#include "src/margins/region_of_attraction.h"
#include "src/core/parallel_indices.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/margins/predicted_margins.h"

namespace cartpole {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

const std::vector<std::string>& initial_state_keys() {
  static const std::vector<std::string> keys = {"x", "x_dot", "theta", "theta_dot"};
  return keys;
}

int initial_state_index(const std::string& key) {
  const auto& keys = initial_state_keys();
  return static_cast<int>(std::find(keys.begin(), keys.end(), key) - keys.begin());
}

double default_region_extent(const std::string& key, const Scenario& scenario) {
  if (key == "theta") return 0.95 * scenario.fall_angle;  // a start past it is refused
  if (key == "theta_dot") return 5.0;
  if (key == "x_dot") return 2.0;
  // x: 1 m, or 90 % of the way to the nearer end of the track.
  const double lower = scenario.model.track_lower() + scenario.track_margin;
  const double upper = scenario.model.track_upper() - scenario.track_margin;
  return std::min(1.0, 0.9 * std::min(-lower, upper));
}

void check_region_keys(const std::string& a, const std::string& b) {
  const auto& keys = initial_state_keys();
  for (const std::string& key : {a, b}) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      throw Error("--region: '" + key + "' is not an initial-state key" + did_you_mean(key, keys) +
                  "; expected two of " + join(keys) + ", e.g. --region theta,theta_dot");
    }
  }
  if (a == b) throw Error("--region: '" + a + "' twice; expected two different initial-state keys");
}

RegionOfAttraction find_region_of_attraction(const MarginRuns& runs, const RegionSettings& settings) {
  check_region_keys(settings.key_a, settings.key_b);
  if (settings.rays < 3) throw Error("--rays: expected at least 3 rays, got " + std::to_string(settings.rays));
  if (settings.grid < 0 || settings.grid == 1) {
    throw Error("--region-grid: expected 0 (no pass map) or at least 2 points a side, got " + std::to_string(settings.grid));
  }
  const Scenario scenario = runs.load();
  RegionOfAttraction region;
  region.key_a = settings.key_a;
  region.key_b = settings.key_b;
  region.extent_a = settings.extent_a.value_or(default_region_extent(settings.key_a, scenario));
  region.extent_b = settings.extent_b.value_or(default_region_extent(settings.key_b, scenario));
  for (const double e : {region.extent_a, region.extent_b}) {
    if (!(e > 0.0) || !std::isfinite(e)) throw Error("--region-extent: expected extents > 0, got " + format_double(e));
  }
  region.grid = settings.grid;
  const long long before = runs.runs_done();
  // From the upright: the two keys at (a, b), the other two at 0.
  auto at = [&](double a, double b) {
    std::vector<std::string> lines;
    for (const std::string& key : initial_state_keys()) {
      const double v = key == settings.key_a ? a : key == settings.key_b ? b : 0.0;
      lines.push_back("initial_state." + key + "=" + format_double(v));
    }
    return lines;
  };
  // The pass map first: one batch.
  std::vector<std::vector<std::string>> batch;
  std::vector<std::pair<double, double>> points;
  for (int j = 0; j < settings.grid; ++j) {
    for (int i = 0; i < settings.grid; ++i) {
      const double a = region.extent_a * (-1.0 + 2.0 * i / (settings.grid - 1));
      const double b = region.extent_b * (-1.0 + 2.0 * j / (settings.grid - 1));
      points.emplace_back(a, b);
      batch.push_back(at(a, b));
    }
  }
  const std::vector<RunFacts> cells = runs.run_all(batch, settings.workers);
  for (size_t i = 0; i < cells.size(); ++i) {
    region.cells.push_back({points[i].first, points[i].second, cells[i].passed, cells[i].result});
  }
  // The rays, each searched on its own (the workers share the rays).
  region.rays.resize(static_cast<size_t>(settings.rays));
  auto search_ray = [&](RegionRay& ray) {
    const double ca = std::cos(ray.angle), sb = std::sin(ray.angle);
    BoundarySearchSettings s;
    s.lower = 0.0;
    s.upper = 1.0;
    s.tolerance = settings.tolerance;
    s.prescan_points = settings.prescan_points;
    ray.search = search_boundary(s, [&](const std::vector<double>& values) {
      std::vector<std::vector<std::string>> probes;
      for (const double r : values) probes.push_back(at(r * region.extent_a * ca, r * region.extent_b * sb));
      std::vector<ProbeOutcome> out;
      for (const RunFacts& f : runs.run_all(probes, 1)) out.push_back({f.passed, f.result, -1});
      return out;
    });
    switch (ray.search.outcome) {
      case BoundaryOutcome::found: ray.radius = ray.search.boundary(); break;
      case BoundaryOutcome::both_pass: ray.radius = 1.0; break;
      case BoundaryOutcome::both_fail: ray.radius = 0.0; break;
      case BoundaryOutcome::not_monotone: {
        // The inner boundary: the first change from the upright along the pre-scan.
        const std::vector<Probe>& p = ray.search.probes;
        ray.radius = 0.0;
        for (size_t i = 0; i + 1 < p.size(); ++i) {
          if (p[i].outcome.passed && !p[i + 1].outcome.passed) {
            ray.radius = 0.5 * (p[i].value + p[i + 1].value);
            break;
          }
        }
        break;
      }
    }
    ray.a = ray.radius * region.extent_a * ca;
    ray.b = ray.radius * region.extent_b * sb;
  };
  for (int r = 0; r < settings.rays; ++r) region.rays[static_cast<size_t>(r)].angle = 2.0 * kPi * r / settings.rays;
  for_each_index_in_parallel(region.rays.size(), settings.workers, [&](size_t i) { search_ray(region.rays[i]); });
  // The LQR's Lyapunov estimate, on the plant the runs use.
  const PredictedMargins predicted = predict_margins(scenario);
  if (predicted.riccati_solution && !predicted.unavailable) {
    region.lyapunov = lyapunov_region(predicted.plant, *predicted.riccati_solution, predicted.gain,
                                      scenario.actuator.force_limit);
  }
  region.runs = runs.runs_done() - before;
  return region;
}

}  // namespace cartpole
