#include "src/identify/run_directory_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "cartpole/core/error.h"
#include "tests/support/cartpole_command.h"
#include "tests/support/temp_files.h"

namespace cartpole::identify {
namespace {

std::string recorded_run(const std::string& name, const std::string& settings) {
  const std::string dir = (testing::fresh_directory(name + "_" + std::to_string(::getpid())) / "run").string();
  const testing::CommandResult r = testing::run_cartpole("run tests/data/identify/simulated_rig.yaml --quiet --out " + dir +
                                                         " --set duration=0.2 " + settings);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

// At 500 Hz control on 1 ms physics steps, written every second step: one sample per control
// update, two physics steps each, the command the controller held over them.
TEST(RunDirectoryLog, ReadsTheSensedSignalsAndTheCommandAtControlUpdates) {
  const std::string dir = recorded_run("run_directory_log", "--set controller.rate_hz=500 --set outputs.telemetry_decimation=2");
  const ExperimentLog log = read_run_directory_log(dir);
  EXPECT_EQ(log.substeps, 2);
  ASSERT_EQ(log.samples(), 101u);  // t = 0, 0.002, ..., 0.2
  EXPECT_NEAR(log.t[1], 0.002, 1e-15);
  EXPECT_EQ(log.line[1], 3u);
  EXPECT_EQ(log.gravity, 9.8);
  EXPECT_EQ(log.x_dot.size(), log.samples());
  EXPECT_NE(log.force[0], 0.0);  // LQR from an offset start pushes at once
  EXPECT_EQ(log.file, dir + "/telemetry.csv");
}

TEST(RunDirectoryLog, RefusesADecimationThatDoesNotDivideTheControlPeriod) {
  const std::string dir = recorded_run("run_directory_log_decimated", "--set controller.rate_hz=500 --set outputs.telemetry_decimation=3");
  try {
    read_run_directory_log(dir);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/telemetry.csv: written every 3 physics steps, which does not divide the control period of 2 steps"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace cartpole::identify
