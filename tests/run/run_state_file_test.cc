// The run state file (src/run/run_state_file.cc): the sensors' generators, held in a snapshot as
// copies of the engine objects, go to the file as the standard library's text and come back
// exactly; a generator text that does not parse is refused naming the file and the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cartpole/core/error.h"
#include "src/io/file_digest.h"
#include "src/run/run_state_file.h"
#include "cartpole/sim/sensors.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

// A state whose sensors drew noise on every channel (their generators mid-stream).
RunState noisy_state() {
  SensorsConfig config;
  for (SensorChannelConfig* c : {&config.x, &config.x_dot, &config.theta, &config.theta_dot}) c->noise_std = 0.1;
  Sensors sensors(config, 0.001, 42);
  RunState state;
  state.dt = 0.001;
  state.step = 3;
  for (int k = 0; k < 3; ++k) {
    sensors.observe(k * 0.001, JointState{0.01 * k, 0.0, 0.02, 0.0});
    state.sensed = sensors.read();
  }
  state.sensors = sensors.snapshot();
  state.plant.engine = "analytic";
  state.controller.type = "pd";
  return state;
}

TEST(RunStateFile, TheSensorsGeneratorsComeBackExactly) {
  const RunState state = noisy_state();
  const auto path = testing::fresh_directory("run_state_file") / "state.json";
  testing::write_file(path, run_state_file_text(state, RunStateOrigin{"s", "s.yaml", "analytic (rk4)", "m", "0"}));
  const SavedRunState saved = read_run_state_file(path.string());
  for (size_t i = 0; i < 4; ++i) {
    SensorChannelSnapshot a = state.sensors.channels[i], b = saved.state.sensors.channels[i];
    EXPECT_TRUE(a.generator == b.generator) << "channel " << i;
    // The same draws from here on: the normal distribution's cached value came back too.
    for (int n = 0; n < 3; ++n) EXPECT_EQ(a.distribution(a.generator), b.distribution(b.generator)) << "channel " << i;
  }
}

TEST(RunStateFile, RefusesAGeneratorStateThatDoesNotParse) {
  const auto dir = testing::fresh_directory("run_state_file_bad_generator");
  nlohmann::ordered_json file = nlohmann::ordered_json::parse(
      run_state_file_text(noisy_state(), RunStateOrigin{"s", "s.yaml", "analytic (rk4)", "m", "0"}));
  for (const char* field : {"generator", "distribution"}) {
    nlohmann::ordered_json edited = file;
    edited["state"]["sensors"]["channels"][1][field] = "12 34 not-a-number";
    // A consistent checksum: the refusal must come from the field itself.
    const nlohmann::ordered_json content = {{"origin", edited["origin"]}, {"state", edited["state"]}};
    edited["content_sha256"] = sha256_hex(content.dump());
    const auto path = dir / (std::string(field) + ".json");
    testing::write_file(path, edited.dump(1));
    try {
      read_run_state_file(path.string());
      ADD_FAILURE() << field << ": accepted";
    } catch (const Error& error) {
      const std::string expected = std::string(field) == "generator" ? "a std::mt19937_64 state"
                                                                     : "a std::normal_distribution<double> state";
      EXPECT_NE(std::string(error.what()).find(path.string() + ": "), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find(std::string(field) + ": expected " + expected +
                                               ", found text that does not parse as one"),
                std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace cartpole
