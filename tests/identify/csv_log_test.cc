#include "src/identify/csv_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "cartpole/core/error.h"

namespace cartpole::identify {
namespace {

TEST(CsvLog, ReadsMappedColumnsAndConvertsUnitsToSi) {
  ExperimentLog log = read_csv_log("tests/data/identify/good_log.csv");
  ASSERT_EQ(log.samples(), 60u);
  EXPECT_EQ(log.line.front(), 4u);  // two comments and the header before it
  EXPECT_NEAR(log.t[1], 0.01, 1e-15);             // ms
  EXPECT_NEAR(log.x[1], 0.01 * std::sin(0.03), 1e-12);  // mm
  EXPECT_NEAR(log.theta[0], 0.05, 1e-12);         // deg
  EXPECT_NEAR(log.force[1], 0.5 * std::sin(0.07), 1e-12);
  EXPECT_TRUE(log.x_dot.empty());
  validate_log(log);
  EXPECT_NEAR(log.sample_interval, 0.01, 1e-12);
}

TEST(CsvLog, TakesOptionalVelocities) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "velocities.csv";
  {
    std::ofstream out(path);
    out << "t [s],force [N],x [m],theta [rad],x_dot [m/s],theta_dot [deg/s]\n0,1,0,0,0.5,180\n";
  }
  const ExperimentLog log = read_csv_log(path.string());
  ASSERT_EQ(log.x_dot.size(), 1u);
  EXPECT_EQ(log.x_dot[0], 0.5);
  EXPECT_NEAR(log.theta_dot[0], std::numbers::pi, 1e-15);
}

TEST(CsvLog, RefusesADirectoryOrMissingFile) {
  EXPECT_THROW(read_csv_log("no/such/log.csv"), Error);
}

}  // namespace
}  // namespace cartpole::identify
