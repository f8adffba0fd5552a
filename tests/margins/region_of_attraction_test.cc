#include "src/margins/region_of_attraction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

TEST(RegionOfAttraction, RaysFromTheUprightBoundTheLyapunovEstimate) {
  const MarginRuns runs("scenarios/lqr_balance.yaml", {"plant.engine=analytic", "duration=2"}, PassCriterion::status);
  RegionSettings s;
  s.key_a = "theta";
  s.key_b = "theta_dot";
  s.rays = 8;
  s.grid = 3;
  s.tolerance = 0.05;
  s.prescan_points = 3;
  s.workers = 2;
  const RegionOfAttraction region = find_region_of_attraction(runs, s);
  ASSERT_EQ(region.rays.size(), 8u);
  EXPECT_EQ(region.cells.size(), 9u);
  EXPECT_NEAR(region.extent_a, 0.95 * 1.5, 1e-12);
  EXPECT_EQ(region.extent_b, 5.0);
  // The upright itself passes; a corner of the map (theta 1.4, theta_dot 5 the same way) fails.
  EXPECT_TRUE(region.cells[4].passed);
  EXPECT_FALSE(region.cells[8].passed);
  ASSERT_TRUE(region.lyapunov.has_value());
  int bounded_rays = 0;
  for (const RegionRay& ray : region.rays) {
    SCOPED_TRACE(ray.angle);
    EXPECT_GT(ray.radius, 0.0);
    EXPECT_NEAR(ray.a, ray.radius * region.extent_a * std::cos(ray.angle), 1e-12);
    // The Lyapunov estimate lies inside what the runs found (it is a sufficient condition). A ray
    // that passes to its end (radius 1) only says the region reaches past the map, where the
    // estimate may reach too (clang's build puts it at 1.059 on the diagonals, gcc's below 1.05).
    if (ray.radius >= 1.0) continue;
    ++bounded_rays;
    const double da = region.extent_a * std::cos(ray.angle), db = region.extent_b * std::sin(ray.angle);
    EXPECT_LE(lyapunov_radius(*region.lyapunov, Eigen::Vector4d::Zero(), 2, 3, da, db), ray.radius + s.tolerance);
  }
  EXPECT_GE(bounded_rays, 2);  // the corner cell fails: the rays toward it end inside the map
  EXPECT_EQ(region.runs, runs.runs_done());
}

TEST(RegionOfAttraction, RefusesKeysThatAreNotInitialStateKeys) {
  try {
    check_region_keys("theta", "omega");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "--region: 'omega' is not an initial-state key; expected two of x, x_dot, theta, theta_dot, e.g. "
              "--region theta,theta_dot");
  }
  EXPECT_THROW(check_region_keys("theta", "theta"), Error);
  EXPECT_NO_THROW(check_region_keys("x", "x_dot"));
}

}  // namespace
}  // namespace cartpole
