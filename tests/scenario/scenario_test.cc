#include "src/scenario/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "cartpole/core/error.h"
#include "cartpole/core/tape.h"

namespace cartpole {
namespace {

TEST(Scenario, PaperCase2ResolvesEveryField) {
  const Scenario s = load_scenario("scenarios/paper_case2.yaml");
  EXPECT_EQ(s.name, "paper_case2");
  EXPECT_EQ(s.engine, "bullet");
  EXPECT_EQ(s.plant->label(), "bullet (rk4)");
  EXPECT_DOUBLE_EQ(s.dt, 1e-3);
  EXPECT_EQ(s.control_steps, 1);
  EXPECT_DOUBLE_EQ(s.initial_state.theta, 0.2);
  ASSERT_EQ(s.disturbances.size(), 1u);
  const DisturbanceSpec& d = s.disturbances[0];
  EXPECT_EQ(d.kind, "paper_phi");
  EXPECT_EQ(d.unit, "rad/s^2");
  EXPECT_EQ(s.resolved["disturbances"][0]["phi"].as<double>(), 10.0);
  ASSERT_EQ(d.schedule.windows.size(), 2u);
  EXPECT_DOUBLE_EQ(d.schedule.windows[1].start, 12.5);
  // Defaults are written into the resolved tree, so a run can be reproduced from it.
  EXPECT_EQ(s.resolved["sensors"]["theta"]["noise_std"].as<double>(), 0.0);
  // The model's cart <limit effort> is the default force limit.
  EXPECT_EQ(s.resolved["actuator"]["force_limit"].as<double>(), 1e6);
  EXPECT_EQ(s.resolved["actuator"]["gain"].as<double>(), 1.0);
  EXPECT_EQ(s.actuator.gain, 1.0);
  EXPECT_EQ(s.resolved["gravity"].Scalar(), "9.8");
}

TEST(Scenario, ActuatorGainIsANumberOfAtLeastZero) {
  EXPECT_EQ(load_scenario("scenarios/lqr_balance.yaml", {"actuator.gain=0.5"}).actuator.gain, 0.5);
  try {
    load_scenario("scenarios/lqr_balance.yaml", {"actuator.gain=-1"});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("actuator.gain"), std::string::npos) << e.what();
  }
}

TEST(Scenario, CommandLineOverridesReplaceValues) {
  const Scenario s = load_scenario("scenarios/paper_case1.yaml",
                                   {"initial_state.theta=0.1", "plant.engine=analytic", "controller.rate_hz=500",
                                    "sensors.theta.noise_std=0.001"});
  EXPECT_DOUBLE_EQ(s.initial_state.theta, 0.1);
  EXPECT_EQ(s.engine, "analytic");
  EXPECT_EQ(s.control_steps, 2);
  EXPECT_DOUBLE_EQ(s.sensors.theta.noise_std, 0.001);
}

TEST(Scenario, OverrideOfAListEntry) {
  const Scenario s = load_scenario("scenarios/paper_case2.yaml", {"disturbances[0].phi=5"});
  EXPECT_EQ(s.resolved["disturbances"][0]["phi"].as<double>(), 5.0);
}

TEST(Scenario, MalformedOverrideIsAnError) {
  try {
    load_scenario("scenarios/paper_case1.yaml", {"initial_state.theta"});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected key.path=value"), std::string::npos) << e.what();
  }
}

TEST(Scenario, OverrideToUnknownKeyIsNamedAsCommandLine) {
  try {
    load_scenario("scenarios/paper_case1.yaml", {"plant.dtt=0.002"});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--set plant.dtt"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'dt'"), std::string::npos) << m;
  }
}

TEST(Scenario, MalformedOverridePathsAreErrorsNamingTheOverride) {
  for (const std::string assignment : {"disturbances[x].phi=1", "disturbances[].phi=1",
                                       "disturbances[99999999999999999999].phi=1", ".=1", "a..b=1", "=1",
                                       "[0]=1", "controller[0]=1", "disturbances.phi=1", "controller.k1="}) {
    try {
      load_scenario("scenarios/paper_case2.yaml", {assignment});
      ADD_FAILURE() << "expected an error for --set " << assignment;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("scenarios/paper_case2.yaml: --set " + assignment + ": "), std::string::npos)
          << e.what();
    }
  }
}

TEST(Scenario, DuplicateKeysAreFoundAnywhereInTheTree) {
  EXPECT_FALSE(find_duplicate_key(YAML::Load("{a: 1, b: {c: 1, d: [1, {e: 1}]}}"), "f"));
  const std::optional<DuplicateKey> d = find_duplicate_key(YAML::Load("a: 1\nb:\n  - {c: 1}\n  - {c: 1, c: 2}\n"), "f");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->path, "b[1].c");
  EXPECT_EQ(d->key, "c");
  EXPECT_EQ(d->line, 4);
  EXPECT_EQ(d->first_line, 4);
}

TEST(Scenario, ShorteningTheRunOnTheCommandLineCutsTheSchedule) {
  // paper_case2's windows are [2.5, 7.5] and [12.5, 17.5]: a 5 s run keeps the first, and its
  // resolved scenario lists only that one, so the run directory reloads as the same run.
  const Scenario s = load_scenario("scenarios/paper_case2.yaml", {"duration=5"});
  ASSERT_EQ(s.disturbances[0].schedule.windows.size(), 1u);
  EXPECT_DOUBLE_EQ(s.disturbances[0].schedule.windows[0].start, 2.5);
  ASSERT_EQ(s.resolved["disturbances"][0]["windows"].size(), 1u);
  EXPECT_EQ(s.resolved["disturbances"][0]["windows"][0][0].Scalar(), "2.5");
  const Scenario none = load_scenario("scenarios/paper_case2.yaml", {"duration=1"});
  EXPECT_TRUE(none.disturbances[0].schedule.windows.empty());
  EXPECT_EQ(none.resolved["disturbances"][0]["windows"].size(), 0u);
}

TEST(Scenario, TapeBoundCountsEveryColumn) {
  EXPECT_EQ(tape_bytes_per_step(0, 0), 8 + 32 + 40 + 16 + 1 + sizeof(JointLoads));
  EXPECT_EQ(tape_bytes_per_step(2, 3), tape_bytes_per_step(0, 0) + 5 * 8);
}

TEST(Scenario, SensorEncoderCountsBecomeAResolution) {
  const Scenario s = load_scenario("scenarios/lab.yaml");
  EXPECT_NEAR(s.sensors.theta.resolution, 2.0 * M_PI / 8192.0, 1e-15);
  EXPECT_EQ(s.sensors.theta_dot.source, VelocitySource::finite_difference);
  EXPECT_DOUBLE_EQ(s.actuator.force_limit, 30.0);
}

TEST(Scenario, PulseTrainScheduleExpandsToWindows) {
  const Schedule train = Schedule::pulse_train(1.0, 2.0, 0.5, 3, 100.0);
  ASSERT_EQ(train.windows.size(), 3u);
  EXPECT_DOUBLE_EQ(train.windows[2].start, 5.0);
  EXPECT_TRUE(train.active(5.2));
  EXPECT_FALSE(train.active(5.5));  // half-open windows
  EXPECT_EQ(Schedule::pulse_train(0.0, 1.0, 0.1, 0, 3.0).windows.size(), 3u);  // count 0: to the horizon
}

}  // namespace
}  // namespace cartpole
