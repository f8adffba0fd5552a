#include "src/plant/plant_comparison.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cartpole/core/error.h"
#include "src/plant/analytic_plant.h"
#include "tests/plant/test_models.h"

namespace cartpole {
namespace {

TEST(CompareTrajectories, IdenticalPlantsDoNotDeviate) {
  const ModelDescription model = test::table1_model();
  AnalyticPlant a(model, AnalyticPlantConfig{}), b(model, AnalyticPlantConfig{});
  const TrajectoryDeviation deviation = compare_trajectories(a, b, {0, 0, 0.1, 0}, {}, 1.0);
  EXPECT_EQ(deviation.max_abs_theta, 0.0);
  EXPECT_EQ(deviation.max_abs_x, 0.0);
  EXPECT_EQ(deviation.samples, 1000);
}

TEST(CompareTrajectories, MeasuresTheStepSizeError) {
  // Same equations at 10 ms and 1 ms: apart by the 10 ms RK4 error, sampled every 10 ms.
  const ModelDescription model = test::table1_model();
  AnalyticPlant coarse(model, AnalyticPlantConfig{1e-2, {0, 0, -9.8}});
  AnalyticPlant fine(model, AnalyticPlantConfig{1e-3, {0, 0, -9.8}});
  const TrajectoryDeviation deviation = compare_trajectories(coarse, fine, {0, 0, 0.1, 0}, {}, 2.0);
  EXPECT_EQ(deviation.samples, 200);
  EXPECT_GT(deviation.max_abs_theta, 1e-9);
  EXPECT_LT(deviation.max_abs_theta, 1e-2);
  EXPECT_NEAR(coarse.time(), 2.0, 1e-9);
  EXPECT_NEAR(fine.time(), 2.0, 1e-9);
}

TEST(CompareTrajectories, RejectsStepsThatDoNotDivideThePeriod) {
  const ModelDescription model = test::table1_model();
  AnalyticPlant a(model, AnalyticPlantConfig{1e-3, {0, 0, -9.8}});
  AnalyticPlant b(model, AnalyticPlantConfig{3e-4, {0, 0, -9.8}});
  EXPECT_THROW(compare_trajectories(a, b, {}, {}, 1.0), Error);
}

}  // namespace
}  // namespace cartpole
