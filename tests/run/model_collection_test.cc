// The cart-pole URDFs collected from other projects (tests/data/urdf/collected/README.md) and the
// physical variants of tests/data/urdf/accepted/: each loads and balances with LQR from θ0 = 0.05
// rad on the default nominal (taken from the model, nothing copied by hand), on Bullet and on the
// closed form, or is refused with its reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

const std::string kDirectory = "tests/data/urdf/collected/";
const std::string kTemplate = "tests/data/scenarios/collected_model_lqr.yaml";

std::vector<std::string> overrides_for(const std::string& path, const std::string& engine) {
  return {"model=" + std::filesystem::absolute(path).string(), "plant.engine=" + engine};
}

void expect_lqr_balances(const std::string& path, double final_theta_tolerance, double final_rate_tolerance) {
  for (const std::string engine : {"bullet", "analytic"}) {
    SCOPED_TRACE(engine);
    const ScenarioRun run = run_scenario(load_scenario(kTemplate, overrides_for(path, engine)));
    EXPECT_EQ(run.result.status, RunStatus::completed) << run.result.message;
    const JointState end = run.result.tape.true_state.back();
    EXPECT_LT(std::abs(end.theta), final_theta_tolerance);
    EXPECT_LT(std::abs(end.theta_dot), final_rate_tolerance);
    // It recovers toward upright, not away: the peak is the start.
    EXPECT_LE(run.metrics.value("theta_peak_abs"), 0.05 + 1e-9);
  }
}

class BalancingModel : public ::testing::TestWithParam<const char*> {};

TEST_P(BalancingModel, BalancesWithLqrOnTheNominalFromTheModel) {
  expect_lqr_balances(kDirectory + GetParam(), 1e-3, 1e-2);
}

// Every hand-written physical variant balances too. With Coulomb friction, LQR (no integral action)
// ends in a small stick-slip limit cycle around upright (0.02 rad/s measured on the damped fixture),
// hence the looser end tolerances for all of them.
TEST(AcceptedModels, EveryOneBalancesWithLqrOnTheNominalFromTheModel) {
  size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator("tests/data/urdf/accepted")) {
    SCOPED_TRACE(entry.path().string());
    expect_lqr_balances(entry.path().string(), 1e-2, 0.1);
    ++count;
  }
  EXPECT_GE(count, 8u);
}

const char* const kBalancing[] = {
    "bullet3_data_cartpole.urdf",        // PyBullet's data/cartpole.urdf: 10 kg pole, massless root
    "bullet3_pybullet_data_cartpole.urdf",
    "tiny_diff_sim_cartpole.urdf",       // realistic inertias
    "trajopt_jl_cartpole.urdf",
    "jaxsim_cartpole_y_axis.urdf",       // cart along +y, pole about +x, massless frame links
};
INSTANTIATE_TEST_SUITE_P(Collected, BalancingModel, ::testing::ValuesIn(kBalancing),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           std::string name = std::filesystem::path(param_info.param).stem().string();
                           return name;
                         });

struct Refusal {
  const char* file;
  std::vector<std::string> fragments;  // of the message
};

class RefusedModel : public ::testing::TestWithParam<Refusal> {};

TEST_P(RefusedModel, IsRefusedWithItsReason) {
  try {
    load_scenario(kTemplate, overrides_for(kDirectory + GetParam().file, "bullet"));
    ADD_FAILURE() << GetParam().file << " loaded";
  } catch (const Error& e) {
    for (const std::string& fragment : GetParam().fragments) EXPECT_THAT(e.what(), HasSubstr(fragment));
  }
}

// Why each refusal is right is in tests/data/urdf/collected/README.md.
const Refusal kRefused[] = {
    // urdfdom reads a revolute <limit> without lower/upper as [0, 0]: a pole locked at 0.
    {"gz_ros2_cartpole_hanging_damped.urdf",
     {"gz_ros2_cartpole_hanging_damped.urdf:35: joint 'pole_hinge': <limit> needs lower (rad), found none",
      "use a continuous joint for an unbounded angle"}},
    // <inertial> without <inertia>: invalid URDF (urdfdom refuses it too).
    {"humanoid_arm_motion_cartpole_y_axis.urdf",
     {"Inertial element must have inertia element"}},
    // Principal moments 1e-7, 1e-7, 0.01667: no rigid body has them.
    {"ocs2_cartpole.urdf",
     {"ocs2_cartpole.urdf:72: link 'pole': principal moments must satisfy the triangle inequality"}},
    // A prismatic joint without <limit>: invalid URDF (urdfdom refuses it too).
    {"underactuated_cartpole_damped.urdf",
     {"joint 'x': a prismatic joint needs <limit lower upper effort velocity> (m), found no <limit>"}},
    // Its parent link 'world' is never declared.
    {"underactuated_undamped_cartpole_implicit_world.urdf",
     {"joint 'x': parent link 'world' is not defined (links: base, pendulum)"}},
};
INSTANTIATE_TEST_SUITE_P(Collected, RefusedModel, ::testing::ValuesIn(kRefused),
                         [](const ::testing::TestParamInfo<Refusal>& param_info) {
                           return std::filesystem::path(param_info.param.file).stem().string();
                         });

TEST(CollectedModels, EveryCollectedFileHasAnExpectation) {
  std::set<std::string> listed;
  for (const char* file : kBalancing) listed.insert(file);
  for (const Refusal& refusal : kRefused) listed.insert(refusal.file);
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDirectory)) {
    if (entry.path().extension() != ".urdf") continue;
    ++files;
    EXPECT_TRUE(listed.count(entry.path().filename().string())) << entry.path();
  }
  EXPECT_EQ(files, listed.size());
  EXPECT_GE(files, 8u);
}

}  // namespace
}  // namespace cartpole
