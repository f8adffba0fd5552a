#include "src/plant/bullet_plant.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "cartpole/core/error.h"
#include "cartpole/model/urdf_loader.h"
#include "src/plant/analytic_plant.h"
#include "src/plant/plant_comparison.h"
#include "tests/plant/test_models.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

BulletPlantConfig rk4_config(double dt = 1e-3) {
  BulletPlantConfig config;
  config.dt = dt;
  config.integrator = BulletIntegrator::rk4;
  return config;
}

// ---- Accelerations and mass matrix against the closed-form equations ----------------------------

struct NamedModel {
  const char* name;
  ModelDescription (*make)();
};

void PrintTo(const NamedModel& model, std::ostream* out) { *out << model.name; }

class BulletVsAnalytic : public ::testing::TestWithParam<NamedModel> {};

// A random state, cart force and disturbance set: point forces on the pole in each frame
// combination, a point force on the cart, a link torque on the pole and a pole joint torque.
struct RandomCase {
  JointState state;
  PlantInput input;
};

RandomCase random_case(std::mt19937_64& rng, const ModelDescription& model) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto vec = [&](double scale) -> Eigen::Vector3d { return Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * scale; };
  RandomCase c;
  c.state = JointState{unit(rng), 2.0 * unit(rng), M_PI * unit(rng), 5.0 * unit(rng)};
  c.input.cart_force = 10.0 * unit(rng);
  c.input.pole_joint_torque = 0.5 * unit(rng);
  for (Frame force_frame : {Frame::world, Frame::link}) {
    for (Frame point_frame : {Frame::world, Frame::link}) {
      c.input.point_forces.push_back({model.pole_link, vec(3.0), force_frame, vec(0.6), point_frame});
    }
  }
  c.input.point_forces.push_back({model.cart_link, vec(3.0), Frame::link, vec(0.2), Frame::link});
  c.input.point_forces.push_back({model.base_link, vec(3.0), Frame::world, vec(0.2), Frame::world});
  c.input.link_torques.push_back({model.pole_link, vec(0.3), Frame::link});
  c.input.link_torques.push_back({model.pole_link, vec(0.3), Frame::world});
  return c;
}

TEST_P(BulletVsAnalytic, AccelerationsAndMassMatrixAgreeAtRandomStates) {
  const ModelDescription model = GetParam().make();
  BulletPlant bullet(model, BulletPlantConfig{});
  AnalyticPlant analytic(model, AnalyticPlantConfig{});
  std::mt19937_64 rng(20210601);
  double worst_acceleration = 0.0, worst_mass = 0.0;
  for (int i = 0; i < 25; ++i) {
    const RandomCase c = random_case(rng, model);
    const Eigen::Vector2d expected = analytic.accelerations(c.state, c.input);
    const Eigen::Vector2d actual = bullet.accelerations(c.state, c.input);
    const double acceleration_error = (actual - expected).norm() / expected.norm();
    EXPECT_LE(acceleration_error, 1e-9) << "case " << i << ": bullet " << actual.transpose()
                                        << ", analytic " << expected.transpose();
    const Eigen::Matrix2d expected_mass = analytic.mass_matrix(c.state);
    const Eigen::Matrix2d actual_mass = bullet.mass_matrix(c.state);
    const double mass_error = (actual_mass - expected_mass).norm() / expected_mass.norm();
    EXPECT_LE(mass_error, 1e-9) << "case " << i << ":\n" << actual_mass << "\nvs\n" << expected_mass;
    worst_acceleration = std::max(worst_acceleration, acceleration_error);
    worst_mass = std::max(worst_mass, mass_error);
  }
  std::ostringstream worst;
  worst << std::scientific << worst_acceleration << " " << worst_mass;
  RecordProperty("worst_relative_error_acceleration_mass_matrix", worst.str());
}

TEST_P(BulletVsAnalytic, AccelerationsLeaveThePlantStateAlone) {
  const ModelDescription model = GetParam().make();
  BulletPlant bullet(model, BulletPlantConfig{});
  const JointState q{0.1, -0.2, 0.3, 0.4};
  bullet.set_state(q);
  // θ from upright goes through the joint angle Bullet stores: compare with what it read back.
  const JointState before = bullet.state();
  EXPECT_NEAR(before.theta, q.theta, 1e-15);
  std::mt19937_64 rng(7);
  const RandomCase c = random_case(rng, model);
  bullet.accelerations(c.state, c.input);
  bullet.mass_matrix(c.state);
  const JointState after = bullet.state();
  EXPECT_EQ(after.x, before.x);
  EXPECT_EQ(after.x_dot, before.x_dot);
  EXPECT_EQ(after.theta, before.theta);
  EXPECT_EQ(after.theta_dot, before.theta_dot);
  // And no force is left over for the next step: one step equals a step of a fresh plant.
  BulletPlant fresh(model, BulletPlantConfig{});
  fresh.set_state(q);
  bullet.step({});
  fresh.step({});
  EXPECT_EQ(bullet.state().theta_dot, fresh.state().theta_dot);
}

TEST_P(BulletVsAnalytic, LinkPosesAndEnergyAgree) {
  const ModelDescription model = GetParam().make();
  BulletPlant bullet(model, BulletPlantConfig{});
  AnalyticPlant analytic(model, AnalyticPlantConfig{});
  std::mt19937_64 rng(11);
  for (int i = 0; i < 10; ++i) {
    const JointState q = random_case(rng, model).state;
    bullet.set_state(q);
    analytic.set_state(q);
    for (int link = 0; link < static_cast<int>(model.links.size()); ++link) {
      const Eigen::Isometry3d expected = analytic.link_pose(link);
      const Eigen::Isometry3d actual = bullet.link_pose(link);
      EXPECT_LT((actual.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12)
          << "link " << model.links[static_cast<size_t>(link)].name;
    }
    EXPECT_NEAR(bullet.total_energy(), analytic.total_energy(), 1e-12 * (1.0 + std::abs(analytic.total_energy())));
  }
}

std::string model_test_name(const ::testing::TestParamInfo<NamedModel>& param_info) {
  return param_info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Models, BulletVsAnalytic,
                         ::testing::Values(NamedModel{"table1", test::table1_model},
                                           NamedModel{"variant", test::variant_model}),
                         model_test_name);

// The same checks on the model files, through the URDF loader.
class BulletVsAnalyticOnUrdf : public ::testing::TestWithParam<const char*> {};

TEST_P(BulletVsAnalyticOnUrdf, AccelerationsMassMatrixAndPosesAgree) {
  const ModelDescription model = load_model(GetParam());
  BulletPlant bullet(model, BulletPlantConfig{});
  AnalyticPlant analytic(model, AnalyticPlantConfig{});
  std::mt19937_64 rng(20210602);
  for (int i = 0; i < 25; ++i) {
    const RandomCase c = random_case(rng, model);
    const Eigen::Vector2d expected = analytic.accelerations(c.state, c.input);
    EXPECT_LE((bullet.accelerations(c.state, c.input) - expected).norm(), 1e-9 * expected.norm()) << i;
    const Eigen::Matrix2d expected_mass = analytic.mass_matrix(c.state);
    EXPECT_LE((bullet.mass_matrix(c.state) - expected_mass).norm(), 1e-9 * expected_mass.norm()) << i;
    bullet.set_state(c.state);
    analytic.set_state(c.state);
    for (int link = 0; link < static_cast<int>(model.links.size()); ++link) {
      EXPECT_LT((bullet.link_pose(link).matrix() - analytic.link_pose(link).matrix()).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ModelFiles, BulletVsAnalyticOnUrdf,
                         ::testing::Values("models/cartpole.urdf", "models/cartpole_track_2m.urdf",
                                           "models/cartpole_variant.urdf"));

TEST(BulletPlantOnUrdf, LimitsOfTheModelFiles) {
  const ModelDescription table1 = load_model("models/cartpole.urdf");
  const ModelDescription track = load_model("models/cartpole_track_2m.urdf");
  const ModelDescription variant = load_model("models/cartpole_variant.urdf");
  BulletPlant table1_plant(table1, BulletPlantConfig{});
  BulletPlant track_plant(track, BulletPlantConfig{});
  BulletPlant variant_plant(variant, BulletPlantConfig{});
  EXPECT_FALSE(table1_plant.has_track_limits());  // the +-1e6 m rail
  EXPECT_FALSE(table1_plant.has_pole_limits());   // continuous
  EXPECT_TRUE(track_plant.has_track_limits());
  EXPECT_FALSE(variant_plant.has_track_limits());
  EXPECT_TRUE(variant_plant.has_pole_limits());   // revolute, -1.5 .. 1.5 rad
}

TEST(BulletPlantOnUrdf, Rk4TrajectoriesOfTheTable1FileFollowTheClosedFormPlant) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  BulletPlant free_swing(model, BulletPlantConfig{1e-3, {0, 0, -9.8}, BulletIntegrator::rk4});
  AnalyticPlant reference(model, AnalyticPlantConfig{1e-4, {0, 0, -9.8}});
  EXPECT_LE(compare_trajectories(free_swing, reference, {0, 0, 0.1, 0}, {}, 5.0).max_abs_theta, 1e-8);
  PlantInput push;
  push.cart_force = 1.0;
  EXPECT_LE(compare_trajectories(free_swing, reference, {}, push, 2.0).max_abs_theta, 1e-8);
}

// ---- Trajectories --------------------------------------------------------------------------------

const JointState kFreeSwingStart{0.0, 0.0, 0.1, 0.0};
constexpr double kFreeSwingDuration = 5.0;  // s
constexpr double kPushDuration = 2.0;       // s

PlantInput push_1N() {
  PlantInput input;
  input.cart_force = 1.0;
  return input;
}

// The closed-form plant at 0.1 ms is the reference: its RK4 error is ~1e4 times below the 1 ms one.
double theta_deviation_from_reference(const ModelDescription& model, const BulletPlantConfig& config,
                                      const JointState& start, const PlantInput& input, double duration) {
  BulletPlant bullet(model, config);
  AnalyticPlant reference(model, AnalyticPlantConfig{1e-4, config.gravity_W});
  return compare_trajectories(bullet, reference, start, input, duration).max_abs_theta;
}

TEST(BulletPlantTrajectory, Rk4At1msFollowsTheClosedFormPlant) {
  const ModelDescription model = test::table1_model();
  EXPECT_LE(theta_deviation_from_reference(model, rk4_config(), kFreeSwingStart, {}, kFreeSwingDuration), 1e-8);
  EXPECT_LE(theta_deviation_from_reference(model, rk4_config(), JointState{}, push_1N(), kPushDuration), 1e-8);
}

TEST(BulletPlantTrajectory, Rk4At1msFollowsTheClosedFormPlantOnTheVariant) {
  const ModelDescription model = test::variant_model();
  EXPECT_LE(theta_deviation_from_reference(model, rk4_config(), kFreeSwingStart, {}, kFreeSwingDuration), 1e-8);
  // Pushed from hanging (from upright, the tilted variant falls chaotically: round-off decides).
  const JointState hanging{0.0, 0.0, std::numbers::pi, 0.0};
  EXPECT_LE(theta_deviation_from_reference(model, rk4_config(), hanging, push_1N(), kPushDuration), 1e-8);
}

TEST(BulletPlantTrajectory, SemiImplicitEulerConvergesAtFirstOrder) {
  const ModelDescription model = test::table1_model();
  BulletPlantConfig coarse, fine;
  coarse.dt = 1e-3;
  fine.dt = 1e-4;
  for (const bool push : {false, true}) {
    const JointState start = push ? JointState{} : kFreeSwingStart;
    const PlantInput input = push ? push_1N() : PlantInput{};
    const double duration = push ? kPushDuration : kFreeSwingDuration;
    const double coarse_error = theta_deviation_from_reference(model, coarse, start, input, duration);
    const double fine_error = theta_deviation_from_reference(model, fine, start, input, duration);
    EXPECT_GT(coarse_error, 1e-6) << "semi-implicit Euler cannot be this accurate at 1 ms";
    EXPECT_LE(fine_error, 0.15 * coarse_error) << (push ? "push" : "free swing") << ": 1 ms error "
                                               << coarse_error << ", 0.1 ms error " << fine_error;
  }
}

TEST(BulletPlantTrajectory, Rk4ConservesEnergyOnAFreeSwing) {
  BulletPlant plant(test::table1_model(), rk4_config());
  plant.set_state(kFreeSwingStart);
  const double initial = plant.total_energy();
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    plant.step({});
    worst = std::max(worst, std::abs(plant.total_energy() - initial));
  }
  EXPECT_LE(worst, 1e-8);
  EXPECT_NEAR(plant.time(), 5.0, 1e-9);
  EXPECT_GT(std::abs(plant.state().theta), 1.0) << "the pole should have fallen over";
}

// ---- Sign conventions (Table 1 model) -------------------------------------------------------------

TEST(BulletPlantSigns, PositiveThetaLeansTheTipTowardPlusX) {
  const ModelDescription model = test::table1_model();
  BulletPlant plant(model, BulletPlantConfig{});
  plant.set_state({0, 0, 0.1, 0});
  const Eigen::Vector3d tip_W = plant.link_pose(model.pole_link) * Eigen::Vector3d(0, 0, 1.0);
  EXPECT_NEAR(tip_W.x(), std::sin(0.1), 1e-12);
  EXPECT_NEAR(tip_W.z(), std::cos(0.1), 1e-12);
}

TEST(BulletPlantSigns, ForcesAndTorquesAtRestUpright) {
  const ModelDescription model = test::table1_model();
  BulletPlant plant(model, BulletPlantConfig{});
  PlantInput push;
  push.cart_force = 1.0;
  const Eigen::Vector2d pushed = plant.accelerations(JointState{}, push);
  EXPECT_GT(pushed[0], 0.0);
  EXPECT_LT(pushed[1], 0.0);  // +x force on the cart tips the pole back
  PlantInput torque;
  torque.link_torques.push_back({model.pole_link, Eigen::Vector3d(0, 0.1, 0), Frame::world});
  EXPECT_GT(plant.accelerations(JointState{}, torque)[1], 0.0);  // +y torque: theta_ddot > 0
  PlantInput joint_torque;
  joint_torque.pole_joint_torque = 0.1;
  EXPECT_GT(plant.accelerations(JointState{}, joint_torque)[1], 0.0);
}

TEST(BulletPlantSigns, ForceOnTheBaseHasNoEffect) {
  const ModelDescription model = test::table1_model();
  BulletPlant plant(model, BulletPlantConfig{});
  PlantInput on_base;
  on_base.point_forces.push_back({model.base_link, Eigen::Vector3d(100, 5, 3), Frame::world,
                                  Eigen::Vector3d(0, 0, 1), Frame::world});
  const JointState q{0.2, 0.1, 0.3, -0.5};
  EXPECT_EQ(plant.accelerations(q, on_base), plant.accelerations(q, {}));
}

// ---- Engine settings ------------------------------------------------------------------------------

std::map<std::string, std::string> by_name(const std::vector<EngineSetting>& settings) {
  std::map<std::string, std::string> values;
  for (const EngineSetting& setting : settings) values[setting.name] = setting.value_used;
  return values;
}

TEST(BulletPlantEngineSettings, EveryValueReadsBackFromBullet) {
  for (const BulletIntegrator integrator : {BulletIntegrator::semi_implicit, BulletIntegrator::rk4}) {
    for (const auto make : {test::table1_model, test::track_2m_model}) {
      const ModelDescription model = make();
      BulletPlantConfig config;
      config.dt = 5e-4;
      config.integrator = integrator;
      BulletPlant plant(model, config);
      plant.set_state({0, 0, 0.1, 0});
      for (int i = 0; i < 2100 * 2; ++i) plant.step({});  // longer than Bullet's 2 s sleep timeout
      const std::vector<EngineSetting> intended = plant.engine_settings();
      const std::vector<EngineSetting> in_effect = plant.engine_settings_in_effect();
      ASSERT_EQ(intended.size(), in_effect.size());
      for (size_t i = 0; i < intended.size(); ++i) {
        EXPECT_EQ(intended[i].name, in_effect[i].name);
        EXPECT_EQ(in_effect[i].value_used, intended[i].value_used) << intended[i].name;
        EXPECT_FALSE(intended[i].bullet_default.empty()) << intended[i].name;
        EXPECT_FALSE(intended[i].why.empty()) << intended[i].name;
      }
      // The values themselves, as Bullet reports them.
      const auto value = by_name(in_effect);
      EXPECT_EQ(value.at("multibody.linear_damping"), "0");
      EXPECT_EQ(value.at("multibody.angular_damping"), "0");
      EXPECT_GE(std::stod(value.at("multibody.max_coordinate_velocity")), 1e4);
      EXPECT_EQ(value.at("multibody.can_sleep"), "false");
      EXPECT_EQ(value.at("collider.activation_state"), "DISABLE_DEACTIVATION");
      EXPECT_EQ(value.at("collider.collision_filter_mask"), "0");
      EXPECT_EQ(value.at("multibody.has_self_collision"), "false");
      EXPECT_EQ(value.at("multibody.use_rk4_integration"),
                integrator == BulletIntegrator::rk4 ? "true" : "false");
      EXPECT_EQ(value.at("world.contact_manifolds"), "0");
      EXPECT_EQ(value.at("world.gravity"), "0 0 -9.8");
      EXPECT_EQ(value.at("world.step_size"), "0.0005");
      EXPECT_EQ(value.at("world.substeps_per_step"), "1");
      EXPECT_EQ(value.at("track_limit.bounds"), plant.has_track_limits() ? "-2 2" : "none (unbounded)");
      EXPECT_EQ(value.at("pole_limit.bounds"), "none (unbounded)");
    }
  }
}

TEST(BulletPlantEngineSettings, TheUnboundedRailHasNoConstraintAndTheTrackHasOne) {
  EXPECT_FALSE(BulletPlant(test::table1_model(), BulletPlantConfig{}).has_track_limits());
  EXPECT_TRUE(BulletPlant(test::track_2m_model(), BulletPlantConfig{}).has_track_limits());
}

TEST(BulletPlantEngineSettings, NoDampingSleepOrVelocityClampAtHighSpeed) {
  // Sliding freely at 52 m/s (the fastest scenario) for 3 s with a resting pole hanging down:
  // velocity must stay exactly 52 (no damping, no clamp, no sleeping).
  BulletPlant plant(test::table1_model(), BulletPlantConfig{});
  plant.set_state({0, 52.0, M_PI, 0});
  for (int i = 0; i < 3000; ++i) plant.step({});
  EXPECT_NEAR(plant.state().x_dot, 52.0, 1e-9);
  EXPECT_NEAR(plant.state().x, 156.0, 1e-6);
  EXPECT_NEAR(plant.time(), 3.0, 1e-9);
}

// ---- Finite track ---------------------------------------------------------------------------------

TEST(BulletPlantTrack, CartStopsAtTheLimitUnderASteadyPush) {
  const ModelDescription model = test::track_2m_model();
  for (const double force : {10.0, -10.0}) {
    for (const BulletIntegrator integrator : {BulletIntegrator::semi_implicit, BulletIntegrator::rk4}) {
      BulletPlantConfig config;
      config.integrator = integrator;
      BulletPlant plant(model, config);
      plant.set_state({0, 0, M_PI, 0});  // pole hanging: the push reaches the stop at speed
      PlantInput push;
      push.cart_force = force;
      double farthest = 0.0;
      for (int i = 0; i < 4000; ++i) {
        plant.step(push);
        farthest = std::max(farthest, std::abs(plant.state().x));
      }
      const double limit = std::copysign(2.0, force);
      EXPECT_NEAR(plant.state().x, limit, 5e-3) << "force " << force << " " << to_string(integrator);
      EXPECT_LE(farthest, 2.0 + 5e-3) << "force " << force << " " << to_string(integrator);
      EXPECT_LT(std::abs(plant.state().x_dot), 0.05);
    }
  }
}

TEST(BulletPlantTrack, PoleStopsAtItsJointLimit) {
  const ModelDescription model = test::pole_limited_model();
  for (const BulletIntegrator integrator : {BulletIntegrator::semi_implicit, BulletIntegrator::rk4}) {
    BulletPlantConfig config;
    config.integrator = integrator;
    BulletPlant plant(model, config);
    ASSERT_TRUE(plant.has_pole_limits());
    EXPECT_EQ(by_name(plant.engine_settings_in_effect()).at("pole_limit.bounds"), "-0.5 0.5");
    plant.set_state({0, 0, 0.1, 0});  // falls toward +0.5 rad
    double farthest = 0.0;
    for (int i = 0; i < 3000; ++i) {
      plant.step({});
      farthest = std::max(farthest, plant.state().theta);
    }
    EXPECT_NEAR(plant.state().theta, 0.5, 5e-3) << to_string(integrator);
    EXPECT_LE(farthest, 0.5 + 5e-3) << to_string(integrator);
  }
  EXPECT_FALSE(BulletPlant(test::table1_model(), BulletPlantConfig{}).has_pole_limits());
}

TEST(BulletPlantTrack, UnboundedRailLetsTheCartPass) {
  BulletPlant plant(test::table1_model(), BulletPlantConfig{});
  plant.set_state({0, 0, M_PI, 0});
  PlantInput push;
  push.cart_force = 10.0;
  for (int i = 0; i < 4000; ++i) plant.step(push);
  EXPECT_GT(plant.state().x, 10.0);
}

// ---- Determinism ----------------------------------------------------------------------------------

TEST(BulletPlantDeterminism, SameInputsGiveBitIdenticalOutputs) {
  const ModelDescription model = test::variant_model();
  auto run = [&](BulletIntegrator integrator) {
    BulletPlantConfig config;
    config.integrator = integrator;
    BulletPlant plant(model, config);
    plant.set_state({0.1, 0, 0.2, 0});
    std::mt19937_64 rng(99);
    std::vector<double> trace;
    for (int i = 0; i < 2000; ++i) {
      const RandomCase c = random_case(rng, model);
      PlantInput input = c.input;
      const JointState q = plant.state();
      input.cart_force = 20.0 * q.theta + 3.0 * q.theta_dot;
      plant.step(input);
      const JointState s = plant.state();
      trace.insert(trace.end(), {s.x, s.x_dot, s.theta, s.theta_dot, plant.total_energy()});
    }
    return trace;
  };
  for (const BulletIntegrator integrator : {BulletIntegrator::semi_implicit, BulletIntegrator::rk4}) {
    const std::vector<double> first = run(integrator), second = run(integrator);
    ASSERT_EQ(first.size(), second.size());
    EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(double)), 0);
  }
}

TEST(BulletPlantDeterminism, SetStateRestartsTheClockAndTheMotion) {
  BulletPlant plant(test::table1_model(), BulletPlantConfig{});
  plant.set_state({0, 0, 0.1, 0});
  for (int i = 0; i < 500; ++i) plant.step(push_1N());
  const JointState after_first = plant.state();
  plant.set_state({0, 0, 0.1, 0});
  EXPECT_EQ(plant.time(), 0.0);
  for (int i = 0; i < 500; ++i) plant.step(push_1N());
  EXPECT_EQ(plant.state().theta, after_first.theta);
  EXPECT_EQ(plant.state().x, after_first.x);
  EXPECT_NEAR(plant.time(), 0.5, 1e-12);
}

TEST(BulletPlantLifetime, KeepsItsOwnCopyOfTheModel) {
  std::unique_ptr<BulletPlant> plant;
  {
    const ModelDescription model = test::variant_model();
    plant = std::make_unique<BulletPlant>(model, BulletPlantConfig{});
  }
  const ModelDescription same = test::variant_model();
  plant->set_state({0.1, 0, 0.2, 0});
  plant->step({});
  EXPECT_TRUE(plant->link_pose(1).isApprox(link_pose_in_world(same, 1, plant->state()), 1e-15));
}

// ---- Validation -----------------------------------------------------------------------------------

void expect_error(const std::function<void()>& action, const std::string& fragment) {
  try {
    action();
    ADD_FAILURE() << "expected cartpole::Error containing '" << fragment << "'";
  } catch (const Error& error) {
    EXPECT_THAT(error.what(), HasSubstr(fragment));
  }
}

TEST(BulletPlantConfigValidation, RejectsBadFieldsNamingThem) {
  const ModelDescription model = test::table1_model();
  for (const double dt : {0.0, -1e-3, std::nan(""), HUGE_VAL, 2.0}) {
    BulletPlantConfig config;
    config.dt = dt;
    expect_error([&] { BulletPlant(model, config); }, "BulletPlantConfig.dt");
  }
  BulletPlantConfig bad_gravity;
  bad_gravity.gravity_W.z() = std::nan("");
  expect_error([&] { BulletPlant(model, bad_gravity); }, "BulletPlantConfig.gravity_W");
  BulletPlantConfig bad_integrator;
  bad_integrator.integrator = static_cast<BulletIntegrator>(7);
  expect_error([&] { validate(bad_integrator); }, "BulletPlantConfig.integrator: expected semi_implicit or rk4, got value 7");
  EXPECT_NO_THROW(validate(BulletPlantConfig{}));
}

TEST(BulletPlantConfigValidation, RejectsInputsOnLinksThatDoNotExist) {
  const ModelDescription model = test::table1_model();
  BulletPlant plant(model, BulletPlantConfig{});
  PlantInput input;
  input.point_forces.push_back({7, Eigen::Vector3d::UnitX(), Frame::world, Eigen::Vector3d::Zero(), Frame::link});
  expect_error([&] { plant.step(input); }, "PlantInput.point_forces: link index 7 is not a link of model 'table1_in_code' (it has 3 links)");
  PlantInput torque;
  torque.link_torques.push_back({-1, Eigen::Vector3d::UnitX(), Frame::world});
  expect_error([&] { plant.accelerations({}, torque); }, "PlantInput.link_torques: link index -1");
  expect_error([&] { plant.link_pose(3); }, "link index 3");
}

TEST(BulletPlantConfigValidation, RejectsAModelTheMultibodyCannotRepresent) {
  ModelDescription model = test::table1_model();
  model.pole_body.mass = -0.2;
  expect_error([&] { BulletPlant(model, BulletPlantConfig{}); },
               "link 'pole': mass (with the links welded to it) must be finite and >= 0 kg");
}

}  // namespace
}  // namespace cartpole
