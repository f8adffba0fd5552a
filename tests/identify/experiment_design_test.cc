// `cartpole identify --design` end to end: the designed scenario keeps |θ| below its bound, its
// run directory is the identifier's input, and run on a rig whose truth the identifier is not
// told (the truth of simulated_rig.yaml, given with --set) it recovers the mass combinations.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "src/io/telemetry_csv.h"
#include "tests/support/cartpole_command.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

// The rig's truth and sensors (simulated_rig.yaml), over the designed scenario's ideal ones.
const char* const kRig =
    " --set model_overrides.links.cart.mass=0.7 --set model_overrides.links.pole.com=[0,0,0.45]"
    " --set model_overrides.links.pole.inertia.ixx=0.012 --set model_overrides.links.pole.inertia.iyy=0.012"
    " --set model_overrides.joints.cart_slide.damping=0.4 --set model_overrides.joints.cart_slide.friction=0.1"
    " --set model_overrides.joints.pole_hinge.damping=0.003"
    " --set sensors.theta.counts_per_revolution=8192 --set sensors.theta.noise_std=0.0002 --set sensors.theta.delay=0.002"
    " --set sensors.x.resolution=0.0001 --set sensors.x.noise_std=0.0002 --set sensors.x.delay=0.002"
    " --set sensors.theta_dot.source=finite_difference --set sensors.theta_dot.filter_time_constant=0.01"
    " --set sensors.x_dot.source=finite_difference --set sensors.x_dot.filter_time_constant=0.01";

class ExperimentDesign : public ::testing::Test {
 protected:
  void SetUp() override { scratch_ = testing::fresh_directory("experiment_design_" + std::to_string(::getpid())); }
  void TearDown() override { fs::remove_all(scratch_); }
  fs::path scratch_;
};

double max_abs_true_theta(const std::string& run) {
  const Tape tape = read_telemetry_csv(run + "/telemetry.csv");
  double m = 0.0;
  for (const JointState& q : tape.true_state) m = std::max(m, std::abs(q.theta));
  return m;
}

nlohmann::json identify_run(const std::string& run, const std::string& fit) {
  const testing::CommandResult f = testing::run_cartpole(
      "identify --model models/cartpole.urdf --log " + run +
      " --fit cart.mass --fit pole.com --fit pole.inertia --fit cart.damping --fit pole.damping --fit cart.friction"
      " --fix pole.mass=0.2 --fix input.delay=2 --out " + fit);
  EXPECT_EQ(f.exit_code, 0) << f.output;
  std::ifstream in(fs::path(fit) / "fit.json");
  return nlohmann::json::parse(in);
}

const std::map<std::string, double> kCombinations = {{"M + m", 0.9}, {"m·l", 0.09}, {"J + m·l²", 0.012 + 0.2 * 0.45 * 0.45}};

// The default chirp, run on the hidden rig: each combination inside its 95 % interval and within
// 5 % (the model starts 11 % to 25 % off; one seed's error is 0.1-4 %: docs/identification.md).
TEST_F(ExperimentDesign, AChirpExperimentKeepsItsBoundAndIdentifiesTheRig) {
  const std::string design = (scratch_ / "chirp.yaml").string();
  const testing::CommandResult d =
      testing::run_cartpole("identify --design --model models/cartpole.urdf --duration 5 --out " + design);
  ASSERT_EQ(d.exit_code, 0) << d.output;
  EXPECT_NE(d.output.find("wrote " + design + ": LQR on models/cartpole.urdf's nominal plus a chirp of "), std::string::npos) << d.output;
  EXPECT_NE(d.output.find("amplitude chosen: the linearized closed loop gives "), std::string::npos) << d.output;
  EXPECT_NE(d.output.find("< --theta-bound 0.1 rad"), std::string::npos) << d.output;
  const std::string text = testing::read_file(design);
  EXPECT_NE(text.find("  type: lqr_excited\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  excitation: chirp\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# LQR gain K on (x, x_dot, theta, theta_dot)"), std::string::npos) << text;
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch_), fs::directory_iterator()), 1) << "the draft is gone";

  const std::string rig = (scratch_ / "rig").string();
  ASSERT_EQ(testing::run_cartpole("run " + design + kRig + " --quiet --out " + rig).exit_code, 0);
  const nlohmann::json j = identify_run(rig, (scratch_ / "fit").string());
  ASSERT_EQ(j["combinations"].size(), 3u);
  for (const nlohmann::json& c : j["combinations"]) {
    const double t = kCombinations.at(c["name"].get<std::string>());
    EXPECT_NEAR(c["value"].get<double>(), t, 0.05 * t) << c.dump();
    EXPECT_LE(c["interval_95"][0].get<double>(), t) << c.dump();
    EXPECT_GE(c["interval_95"][1].get<double>(), t) << c.dump();
  }
}

// PRBS under a tighter bound: the bound holds as designed, the excitation is in the commanded
// force, and the run identifies (less accurately than the chirp: docs/identification.md).
TEST_F(ExperimentDesign, APrbsExperimentKeepsItsBoundWithTheExcitationInTheCommandedForce) {
  const std::string design = (scratch_ / "prbs.yaml").string();
  const testing::CommandResult d = testing::run_cartpole("identify --design --model models/cartpole.urdf --excitation prbs "
                                                         "--theta-bound 0.05 --duration 5 --seed 3 --out " + design);
  ASSERT_EQ(d.exit_code, 0) << d.output;
  EXPECT_NE(d.output.find("< --theta-bound 0.05 rad"), std::string::npos) << d.output;
  const std::string text = testing::read_file(design);
  EXPECT_NE(text.find("  excitation: prbs\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  prbs_seed: 4\n"), std::string::npos) << text;
  // As designed (the model as given, ideal sensors) the run keeps the bound and uses most of it.
  const std::string nominal = (scratch_ / "nominal").string();
  ASSERT_EQ(testing::run_cartpole("run " + design + " --quiet --out " + nominal).exit_code, 0);
  const double theta = max_abs_true_theta(nominal);
  EXPECT_LT(theta, 0.05);
  EXPECT_GT(theta, 0.025);
  const Tape tape = read_telemetry_csv(nominal + "/telemetry.csv");
  const int e = tape.controller_channel("excitation"), feedback = tape.controller_channel("force_feedback");
  ASSERT_GE(e, 0);
  ASSERT_GE(feedback, 0);
  for (size_t r = 0; r + 1 < tape.rows(); r += 97) {
    ASSERT_DOUBLE_EQ(tape.force_command[r], tape.controller(r, static_cast<size_t>(feedback)) + tape.controller(r, static_cast<size_t>(e)));
    ASSERT_NEAR(std::abs(tape.controller(r, static_cast<size_t>(e))), 2.62, 0.5) << "±A";
  }
  const std::string rig = (scratch_ / "rig").string();
  ASSERT_EQ(testing::run_cartpole("run " + design + kRig + " --quiet --out " + rig).exit_code, 0);
  const nlohmann::json j = identify_run(rig, (scratch_ / "fit").string());
  for (const nlohmann::json& c : j["combinations"]) {
    const double t = kCombinations.at(c["name"].get<std::string>());
    EXPECT_TRUE(c["determined"].get<bool>()) << c.dump();
    EXPECT_NEAR(c["value"].get<double>(), t, 0.15 * t) << c.dump();
  }
}

TEST_F(ExperimentDesign, AnAmplitudeTheBoundCannotHoldIsRefusedAndNothingIsWritten) {
  const std::string design = (scratch_ / "loud.yaml").string();
  const testing::CommandResult r = testing::run_cartpole(
      "identify --design --model models/cartpole.urdf --amplitude 40 --theta-bound 0.05 --duration 3 --out " + design);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("error: --amplitude 40: the designed run on models/cartpole.urdf reaches |theta| = "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("above --theta-bound 0.05 rad; about "), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(scratch_)) << "neither the scenario nor its draft";
  // A given amplitude the bound holds is kept as given.
  const testing::CommandResult quiet = testing::run_cartpole(
      "identify --design --model models/cartpole.urdf --amplitude 1.5 --theta-bound 0.05 --duration 3 --out " + design);
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_NE(quiet.output.find("chirp of 1.5 N"), std::string::npos) << quiet.output;
  EXPECT_NE(quiet.output.find("amplitude given"), std::string::npos) << quiet.output;
  EXPECT_NE(testing::read_file(design).find("  excitation_amplitude: 1.5\n  chirp_start_hz: 0.2\n  chirp_end_hz: 5\n  chirp_sweep_time: 3\n"),
            std::string::npos);
}

}  // namespace
}  // namespace cartpole
