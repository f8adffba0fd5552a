// The direct steps (src/plant/bullet_direct_step.h) against Bullet's world pipeline
// (BulletPlantConfig.direct_stepping = false), to the bit, step after step, for both integrators,
// on the shipped models, the models built in code, the accepted test URDFs and the collected ones,
// with and without joint damping and friction; and the world pipeline kept wherever an end stop
// can act.
#include "src/plant/bullet_direct_step.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "cartpole/model/urdf_loader.h"
#include "src/plant/bullet_plant.h"
#include "tests/plant/test_models.h"

namespace cartpole {
namespace {

struct NamedModel {
  std::string name;
  ModelDescription model;
};

ModelDescription with_joint_dynamics(ModelDescription model, double cart_damping, double cart_friction,
                                     double pole_damping, double pole_friction) {
  Joint& cart = model.joints.at(static_cast<size_t>(model.cart_joint));
  Joint& pole = model.joints.at(static_cast<size_t>(model.pole_joint));
  cart.damping = cart_damping;
  cart.friction = cart_friction;
  pole.damping = pole_damping;
  pole.friction = pole_friction;
  return model;
}

std::vector<NamedModel> all_models() {
  std::vector<NamedModel> models;
  for (const char* file : {"models/cartpole.urdf", "models/cartpole_variant.urdf", "models/cartpole_track_1m.urdf",
                           "models/cartpole_track_2m.urdf"}) {
    models.push_back({file, load_model(file)});
  }
  models.push_back({"table1_model", test::table1_model()});
  models.push_back({"variant_model", test::variant_model()});
  models.push_back({"track_2m_model", test::track_2m_model()});
  models.push_back({"pole_limited_model", test::pole_limited_model()});
  for (const char* file : {"cart_along_y_pole_about_x.urdf", "hanging_at_joint_zero.urdf", "joint_damping_friction.urdf",
                           "pitched_joint_frame.urdf", "point_mass_pole.urdf", "tip_mass_welded_to_pole.urdf",
                           "massless_tip_and_sensor_links.urdf"}) {
    const std::string path = std::string("tests/data/urdf/accepted/") + file;
    models.push_back({path, load_model(path)});
  }
  for (const char* file : {"bullet3_data_cartpole.urdf", "bullet3_pybullet_data_cartpole.urdf", "tiny_diff_sim_cartpole.urdf",
                           "trajopt_jl_cartpole.urdf", "jaxsim_cartpole_y_axis.urdf"}) {
    const std::string path = std::string("tests/data/urdf/collected/") + file;
    models.push_back({path, load_model(path)});
  }
  // The damped, frictional lab model, and damping alone (which semi-implicit steps directly).
  models.push_back({"cartpole.urdf damped, frictional", with_joint_dynamics(load_model("models/cartpole.urdf"), 0.5, 0.2, 0.002, 0.0)});
  models.push_back({"cartpole.urdf damped", with_joint_dynamics(load_model("models/cartpole.urdf"), 0.5, 0.0, 0.002, 0.0)});
  models.push_back({"cartpole.urdf pole friction", with_joint_dynamics(load_model("models/cartpole.urdf"), 0.0, 0.0, 0.001, 0.002)});
  return models;
}

// Actuation, pole torques, point forces in either frame, link torques, an occasional hard push
// (a disturbance), and a restart part way.
PlantInput random_input(const ModelDescription& model, int k, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PlantInput input;
  input.cart_force = 3.0 * u(rng) + (k % 500 < 20 ? 25.0 : 0.0);
  input.pole_joint_torque = 0.1 * u(rng);
  if (k % 7 == 0) input.point_forces.push_back({model.pole_link, {u(rng), 0.0, u(rng)}, Frame::world, {0, 0, 0.4}, Frame::link});
  if (k % 13 == 0) input.point_forces.push_back({model.cart_link, {0.0, u(rng), u(rng)}, Frame::link, {0.1, 0, 0}, Frame::link});
  if (k % 11 == 0) input.link_torques.push_back({model.pole_link, {0.0, 0.05 * u(rng), 0.0}, Frame::world});
  return input;
}

void expect_bit_identical(const ModelDescription& model, BulletIntegrator integrator, int steps) {
  BulletPlantConfig direct_config, world_config;
  direct_config.integrator = world_config.integrator = integrator;
  world_config.direct_stepping = false;
  BulletPlant direct(model, direct_config), world(model, world_config);
  ASSERT_FALSE(world.steps_directly());
  const JointState start{0.05, -0.2, 0.1, 0.5};
  const JointState restart{-0.02, 0.0, -0.05, 0.0};  // at rest: stick-slip with friction
  direct.set_state(start);
  world.set_state(start);
  std::mt19937_64 rng(11);
  for (int k = 0; k < steps; ++k) {
    if (k == steps / 2) {
      direct.set_state(restart);
      world.set_state(restart);
    }
    const PlantInput input = random_input(model, k, rng);
    direct.step(input);
    world.step(input);
    const JointState a = direct.state(), b = world.state();
    ASSERT_EQ(a.x, b.x) << "step " << k;
    ASSERT_EQ(a.x_dot, b.x_dot) << "step " << k;
    ASSERT_EQ(a.theta, b.theta) << "step " << k;
    ASSERT_EQ(a.theta_dot, b.theta_dot) << "step " << k;
    const JointDynamicsForces fa = direct.joint_dynamics_forces(), fb = world.joint_dynamics_forces();
    ASSERT_TRUE(fa.damping == fb.damping && fa.friction == fb.friction && fa.stuck == fb.stuck) << "step " << k;
  }
  for (size_t link = 0; link < model.links.size(); ++link) {
    EXPECT_TRUE(direct.link_pose(static_cast<int>(link)).matrix() == world.link_pose(static_cast<int>(link)).matrix());
  }
  EXPECT_EQ(direct.total_energy(), world.total_energy());
}

TEST(BulletDirectStep, IsBitIdenticalToTheWorldPipelineForBothIntegrators) {
  int direct_cases = 0;
  for (const NamedModel& named : all_models()) {
    for (BulletIntegrator integrator : {BulletIntegrator::semi_implicit, BulletIntegrator::rk4}) {
      SCOPED_TRACE(named.name + " " + to_string(integrator));
      BulletPlantConfig config;
      config.integrator = integrator;
      const BulletPlant plant(named.model, config);
      const JointDynamics dynamics = joint_dynamics_of(named.model);
      // The world pipeline is kept whenever an end stop can act, and for semi-implicit friction
      // (Bullet's velocity motors, solved with the limits).
      const bool friction_motor = integrator == BulletIntegrator::semi_implicit && (dynamics.friction.array() != 0.0).any();
      const bool expected_direct = !plant.has_track_limits() && !plant.has_pole_limits() && !friction_motor;
      EXPECT_EQ(plant.steps_directly(), expected_direct);
      direct_cases += expected_direct ? 1 : 0;
      expect_bit_identical(named.model, integrator, 4000);
    }
  }
  EXPECT_GE(direct_cases, 20);
}

TEST(BulletDirectStep, EndStopsKeepTheWorldPipeline) {
  for (BulletIntegrator integrator : {BulletIntegrator::semi_implicit, BulletIntegrator::rk4}) {
    BulletPlantConfig config;
    config.integrator = integrator;
    EXPECT_TRUE(BulletPlant(load_model("models/cartpole.urdf"), config).steps_directly());
    EXPECT_FALSE(BulletPlant(load_model("models/cartpole_track_1m.urdf"), config).steps_directly());
    EXPECT_FALSE(BulletPlant(load_model("models/cartpole_variant.urdf"), config).steps_directly());  // pole limits
    // The stop acts: a cart pushed into the 1 m track's end stays within it.
    BulletPlant plant(load_model("models/cartpole_track_1m.urdf"), config);
    plant.set_state({0.9, 2.0, 0.0, 0.0});
    PlantInput push;
    push.cart_force = 20.0;
    for (int k = 0; k < 500; ++k) plant.step(push);
    EXPECT_LE(plant.state().x, 1.0 + 1e-3) << to_string(integrator);
  }
  BulletPlantConfig semi;
  EXPECT_FALSE(BulletPlant(load_model("tests/data/urdf/accepted/joint_damping_friction.urdf"), semi).steps_directly());
}

}  // namespace
}  // namespace cartpole
