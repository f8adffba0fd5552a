// End to end: a simulated rig recorded with cartpole itself (tests/data/identify/simulated_rig.yaml:
// known model_overrides, encoder quantization, noise, a 2 ms sensor delay) is identified from its
// run directory, or from the same signals as a CSV log, starting from models/cartpole.urdf.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <nlohmann/json.hpp>

#include "src/io/telemetry_csv.h"
#include "tests/support/cartpole_command.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

// The rig's truth (simulated_rig.yaml); pole.mass is the URDF's 0.2 kg.
const std::map<std::string, double> kTruth = {{"cart.mass", 0.7},    {"pole.com", 0.45},     {"pole.inertia", 0.012},
                                              {"cart.damping", 0.4}, {"pole.damping", 0.003}, {"cart.friction", 0.1}};

class IdentifyAcceptance : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = testing::fresh_directory("identify_acceptance_" + std::to_string(::getpid()));
    rig_ = (scratch_ / "rig").string();
    const testing::CommandResult r = testing::run_cartpole("run tests/data/identify/simulated_rig.yaml --quiet --out " + rig_);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  void TearDown() override { fs::remove_all(scratch_); }

  nlohmann::json identify(const std::string& logs, const std::string& options, std::string* output = nullptr) {
    const std::string out = (scratch_ / "fit").string();
    fs::remove_all(out);
    const testing::CommandResult r =
        testing::run_cartpole("identify --model models/cartpole.urdf --log " + logs + " " + options + " --out " + out);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    if (output) *output = r.output;
    std::ifstream in(fs::path(out) / "fit.json");
    return nlohmann::json::parse(in);
  }

  static const nlohmann::json& parameter(const nlohmann::json& fit, const std::string& key) {
    for (const nlohmann::json& p : fit["parameters"]) {
      if (p["key"] == key) return p;
    }
    throw std::runtime_error("no parameter " + key);
  }

  fs::path scratch_;
  std::string rig_;
};

TEST_F(IdentifyAcceptance, RecoversTheRigWithinItsIntervalsAndPredictsItOnBullet) {
  std::string output;
  const nlohmann::json fit = identify(rig_,
                                      "--fit cart.mass --fit pole.com --fit pole.inertia --fit cart.damping --fit pole.damping "
                                      "--fit cart.friction --fix pole.mass=0.2 --fix input.delay=2",
                                      &output);
  // One seed, six values: each inside its 95 % interval would fail by chance on one seed in four
  // (1 − 0.95⁶). How often the 95 % intervals hold is measured over 20 seeds by
  // bench/identify_bench --seeds 20; here each value must lie within 3 σ (99.7 %).
  for (const auto& [key, truth] : kTruth) {
    const nlohmann::json& p = parameter(fit, key);
    ASSERT_TRUE(p["identifiable"].get<bool>()) << key;
    const double value = p["value"], sigma = p["standard_error"];
    const double lo = value - 3.0 * sigma, hi = value + 3.0 * sigma;
    EXPECT_LE(lo, truth) << key << " = " << p["value"] << " ± " << p["standard_error"];
    EXPECT_GE(hi, truth) << key << " = " << p["value"] << " ± " << p["standard_error"];
  }
  // The well-determined ones are also close in absolute terms (the intervals are not vacuous).
  EXPECT_NEAR(parameter(fit, "cart.mass")["value"].get<double>(), 0.7, 0.01);
  EXPECT_NEAR(parameter(fit, "cart.friction")["value"].get<double>(), 0.1, 0.01);
  EXPECT_EQ(parameter(fit, "pole.mass")["role"], "fixed");
  // The identified model predicts the rig open-loop on Bullet far better than the URDF as given.
  const nlohmann::json& replay = fit["experiments"][0];
  EXPECT_LT(replay["bullet_replay_fitted"]["rms_theta"].get<double>(), 0.1 * replay["bullet_replay_given_model"]["rms_theta"].get<double>());
  EXPECT_LT(replay["bullet_replay_fitted"]["rms_theta"].get<double>(), 0.01);
  EXPECT_NE(output.find("Bullet replay of"), std::string::npos) << output;
  // identified.yaml is a model_overrides block of the model's own names.
  const std::string yaml = testing::read_file(scratch_ / "fit" / "identified.yaml");
  EXPECT_NE(yaml.find("model_overrides:\n  links:\n    cart:\n      mass: 0."), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  joints:\n    cart_slide:\n      damping: "), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("      mass: 0.2\n"), std::string::npos) << "the fixed pole mass the fit assumed: " << yaml;
  // Pasted into the rig's scenario in place of its true overrides, it runs.
  std::string scenario = testing::read_file("tests/data/identify/simulated_rig.yaml");
  scenario.erase(scenario.find("model_overrides:"), scenario.find("controller:") - scenario.find("model_overrides:"));
  scenario.replace(scenario.find("../../../models/"), 16, fs::absolute("models/").string());
  testing::write_file(scratch_ / "pasted.yaml", scenario + yaml);
  const testing::CommandResult pasted =
      testing::run_cartpole("run " + (scratch_ / "pasted.yaml").string() + " --quiet --out " + (scratch_ / "pasted").string());
  EXPECT_EQ(pasted.exit_code, 0) << pasted.output;
  EXPECT_NE(testing::read_file(scratch_ / "pasted" / "scenario.yaml").find("cart_slide:"), std::string::npos);
}

TEST_F(IdentifyAcceptance, SearchesTheDelayToTheExactStep) {
  const nlohmann::json fit = identify(rig_, "--fit cart.mass --fit pole.com --fit pole.inertia --fit cart.damping --fit cart.friction "
                                            "--fit input.delay --max-delay-steps 3");
  EXPECT_EQ(fit["delay"]["steps"], 2);
  EXPECT_TRUE(fit["delay"]["searched"].get<bool>());
  EXPECT_EQ(fit["delay"]["trials"].size(), 4u);
}

// The same signals as a rig would log them (its own column names, mm and degrees) and a second run,
// with every mass property fitted: the masses cannot be separated, the combinations can.
TEST_F(IdentifyAcceptance, InseparableMassesAreReportedNotIdentifiableWithTheCombinationsTheDataDetermine) {
  const Tape tape = read_telemetry_csv(rig_ + "/telemetry.csv");
  const fs::path csv = scratch_ / "rig.csv";
  {
    std::ofstream out(csv);
    out << "# map: t=time, force=u, x=cart, theta=angle\ntime [ms],u [N],cart [mm],angle [deg]\n";
    out.precision(17);
    for (size_t k = 0; k + 1 < tape.rows(); ++k) {
      out << tape.t[k] * 1000.0 << "," << tape.force_command[k] << "," << tape.sensed[k].x * 1000.0 << ","
          << tape.sensed[k].theta * 180.0 / std::numbers::pi << "\n";
    }
  }
  std::string output;
  // Two experiments, in both formats: the CSV and a second run of the rig (another noise seed).
  const std::string second = (scratch_ / "rig_seed_2").string();
  const testing::CommandResult r =
      testing::run_cartpole("run tests/data/identify/simulated_rig.yaml --quiet --set seed=2 --out " + second);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json fit = identify(csv.string() + " --log " + second,
                                      "--fit cart.mass --fit pole.mass --fit pole.com --fit pole.inertia --fit cart.damping "
                                      "--fit pole.damping --fit cart.friction --fix input.delay=2",
                                      &output);
  for (const char* key : {"cart.mass", "pole.mass", "pole.com", "pole.inertia"}) {
    const nlohmann::json& p = parameter(fit, key);
    EXPECT_FALSE(p["identifiable"].get<bool>()) << key;
    EXPECT_TRUE(p["value"].is_null()) << key << ": never reported as measured";
  }
  EXPECT_TRUE(parameter(fit, "cart.damping")["identifiable"].get<bool>());
  EXPECT_NE(output.find("pole.mass: NOT identifiable"), std::string::npos) << output;
  EXPECT_NE(output.find("fix one with --fix"), std::string::npos) << output;
  // The combinations the data do determine are the rig's, within their intervals. (Left out of the
  // fit, the rig's 0.003 N·m·s/rad of pole damping is a model error the intervals do not cover:
  // m·l then came out 4.8 % high, ±0.6 %.)
  const std::map<std::string, std::pair<double, double>> combination_truth = {
      {"M + m", {0.9, 0.01}}, {"m·l", {0.09, 0.01}}, {"J + m·l²", {0.012 + 0.2 * 0.45 * 0.45, 0.01}}};
  ASSERT_EQ(fit["combinations"].size(), 3u);
  for (const nlohmann::json& c : fit["combinations"]) {
    ASSERT_TRUE(c["determined"].get<bool>()) << c.dump();
    const auto [truth, relative] = combination_truth.at(c["name"].get<std::string>());
    EXPECT_NEAR(c["value"].get<double>(), truth, relative * truth) << c.dump();
    EXPECT_LE(c["interval_95"][0].get<double>(), truth) << c.dump();
    EXPECT_GE(c["interval_95"][1].get<double>(), truth) << c.dump();
  }
  ASSERT_EQ(fit["experiments"].size(), 2u);
  EXPECT_EQ(fit["experiments"][0]["source"], csv.string());
  EXPECT_EQ(fit["experiments"][1]["source"], second);
  const std::string yaml = testing::read_file(scratch_ / "fit" / "identified.yaml");
  EXPECT_EQ(yaml.find("links:"), std::string::npos) << "no unidentifiable value may be written: " << yaml;
  EXPECT_NE(yaml.find("pole.mass: NOT identifiable"), std::string::npos) << yaml;
}

// A sensor angle bias is measured; a force gain fitted with the mass properties and damping scales
// them all alike and is flagged with them (only the offset is left determined). The rig has no
// Coulomb friction here: balancing a biased angle, its cart creeps, and the smoothed friction's
// error near zero velocity then biases the offset by ~5 % (docs/identification.md, "Limits").
TEST_F(IdentifyAcceptance, MeasuresAnAngleOffsetAndFlagsAGainThatScalesEverything) {
  const std::string biased = (scratch_ / "biased").string();
  const testing::CommandResult r =
      testing::run_cartpole("run tests/data/identify/simulated_rig.yaml --quiet --set sensors.theta.bias=0.01 "
                            "--set model_overrides.joints.cart_slide.friction=0 --out " + biased);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json fit = identify(biased,
                                      "--fit cart.mass --fit pole.com --fit pole.inertia --fit cart.damping --fit pole.damping "
                                      "--fit sensor.theta_offset --fit actuator.gain --fix input.delay=2");
  const nlohmann::json& offset = parameter(fit, "sensor.theta_offset");
  ASSERT_TRUE(offset["identifiable"].get<bool>());
  EXPECT_LE(offset["interval_95"][0].get<double>(), 0.01);
  EXPECT_GE(offset["interval_95"][1].get<double>(), 0.01);
  for (const char* key : {"actuator.gain", "cart.mass", "cart.damping", "pole.damping"}) {
    EXPECT_FALSE(parameter(fit, key)["identifiable"].get<bool>()) << key;
  }
  for (const nlohmann::json& c : fit["combinations"]) EXPECT_FALSE(c["determined"].get<bool>()) << c.dump();
}

// Issue 21's held-out acceptance: fitted on one run of the excited rig (tests/data/identify/
// excited_rig.yaml, the design's chirp on the rig's hidden truth), the model predicts another noise
// seed of it and the LQR-from-offset rig of simulated_rig.yaml (another excitation) open loop over
// 2 s windows within twice the error the rig's true model makes on the same noisy logs.
TEST_F(IdentifyAcceptance, PredictsHeldOutExperimentsWithinTwiceTheTrueModelsError) {
  const std::string fitted_on = (scratch_ / "excited_1").string(), held_out = (scratch_ / "excited_2").string();
  for (const auto& [seed, out] : {std::pair{1, fitted_on}, std::pair{2, held_out}}) {
    const testing::CommandResult r = testing::run_cartpole("run tests/data/identify/excited_rig.yaml --quiet --set seed=" +
                                                           std::to_string(seed) + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  std::string output;
  const nlohmann::json fit = identify(fitted_on + " --holdout " + held_out + " --holdout " + rig_,
                                      "--fit cart.mass --fit pole.com --fit pole.inertia --fit cart.damping --fit pole.damping "
                                      "--fit cart.friction --fix pole.mass=0.2 --fix input.delay=2",
                                      &output);
  ASSERT_EQ(fit["holdout"].size(), 2u) << fit.dump(1);
  for (const nlohmann::json& h : fit["holdout"]) {
    SCOPED_TRACE(h.dump(1));
    ASSERT_FALSE(h["true_model"].is_null());
    EXPECT_EQ(h["horizon"], 2.0);
    EXPECT_GE(h["fitted"]["windows"].get<int>(), 4);
    EXPECT_EQ(h["fitted"]["windows"], h["true_model"]["windows"]);
    EXPECT_LE(h["ratio_fitted_to_true"]["theta"].get<double>(), 2.0);
    EXPECT_LE(h["ratio_fitted_to_true"]["x"].get<double>(), 2.0);
    // Not a vacuous ratio: the URDF as given is far off on the same windows.
    EXPECT_GT(h["given_model"]["rms_theta"].get<double>(), 10.0 * h["fitted"]["rms_theta"].get<double>());
  }
  EXPECT_EQ(fit["holdout"][0]["source"], held_out);
  EXPECT_NE(output.find("held out " + held_out + " (12 windows of 2 s"), std::string::npos) << output;
  EXPECT_NE(output.find("the rig's true model on the same log"), std::string::npos) << output;
  // Held-out logs are not fitted: the fit saw one experiment.
  EXPECT_EQ(fit["experiments"].size(), 1u);
}

}  // namespace
}  // namespace cartpole
