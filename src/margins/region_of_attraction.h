// The region of attraction in the plane of two initial-state keys (x, x_dot, theta, theta_dot):
// from the upright (all four initial-state keys 0), `rays` directions
// θ_j = 2πj/rays, along each the radius r in [0, 1] (a point is r × (extent_a cos θ_j,
// extent_b sin θ_j)) where the runs stop passing, by the boundary search; and a coarse pass map
// of grid × grid starting points over [-extent, extent]². For an LQR, the Lyapunov estimate
// (src/margins/lyapunov_region.h) on the same axes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "src/margins/boundary_search.h"
#include "src/margins/lyapunov_region.h"
#include "src/margins/margin_runs.h"

namespace cartpole {

struct RegionSettings {
  std::string key_a, key_b;           // initial-state keys
  std::optional<double> extent_a, extent_b;  // unset: the key's default (docs/margins.md)
  int rays = 32;
  int grid = 9;            // 0: no pass map
  double tolerance = 0.01; // of the ray's length
  int prescan_points = 5;
  int workers = 1;
};

struct RegionRay {
  double angle = 0.0;  // rad, in the normalized plane
  BoundaryResult search;
  // The boundary point in key units (the inner change for a ray that is not monotone; the ray's
  // end when every point on it passes; the upright when none does).
  double a = 0.0, b = 0.0;
  double radius = 0.0;  // the fraction of the ray
};

struct RegionCell {
  double a = 0.0, b = 0.0;
  bool passed = false;
  std::string result;
};

struct RegionOfAttraction {
  std::string key_a, key_b;
  double extent_a = 0.0, extent_b = 0.0;
  double origin_a = 0.0, origin_b = 0.0;  // the upright: both 0
  std::vector<RegionRay> rays;
  std::vector<RegionCell> cells;  // row-major, b outer
  int grid = 0;
  std::optional<LyapunovRegion> lyapunov;
  long long runs = 0;
};

// The initial-state keys and their default extents.
const std::vector<std::string>& initial_state_keys();
int initial_state_index(const std::string& key);  // in JointState order
double default_region_extent(const std::string& key, const Scenario& scenario);
// Throws cartpole::Error "--region: ..." for a key that is not an initial-state key or the same
// key twice.
void check_region_keys(const std::string& a, const std::string& b);

RegionOfAttraction find_region_of_attraction(const MarginRuns& runs, const RegionSettings& settings);

}  // namespace cartpole
