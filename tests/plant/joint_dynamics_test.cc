// FrictionalStepper against exact solutions (a block on a rail: damping, slip to stick, stick,
// breakaway, reversal), then both plants with the model's joint dynamics against each other.
#include "cartpole/plant/joint_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cartpole/model/urdf_loader.h"
#include "src/plant/analytic_plant.h"
#include "src/plant/bullet_plant.h"
#include "src/plant/plant_comparison.h"

namespace cartpole {
namespace {

// Two decoupled bodies: a 2 kg block on the x joint pushed by `force`, and a 0.5 kg·m² wheel on
// the θ joint, neither with gravity: every trajectory has a closed form.
constexpr double kMass = 2.0, kWheelInertia = 0.5;
AccelerationFunction block_and_wheel(double force, double torque = 0.0) {
  return [=](const JointState&, const Eigen::Vector2d& extra) {
    return Eigen::Vector2d((force + extra[0]) / kMass, (torque + extra[1]) / kWheelInertia);
  };
}

JointDynamics cart_friction(double friction, double damping = 0.0) {
  JointDynamics d;
  d.friction[0] = friction;
  d.damping[0] = damping;
  return d;
}

JointState run(const FrictionalStepper& stepper, JointState state, double duration, double h,
               const AccelerationFunction& accelerations, JointDynamicsForces* last = nullptr) {
  const int steps = static_cast<int>(std::lround(duration / h));
  JointDynamicsForces forces;
  for (int k = 0; k < steps; ++k) forces = stepper.step(state, h, accelerations);
  if (last) *last = forces;
  return state;
}

TEST(FrictionalStepper, ViscousDampingFollowsTheExponential) {
  // v = v0 e^{-bt/M}, x = v0 M/b (1 - e^{-bt/M}); damping at every RK4 stage: 4th-order error.
  const double b = 0.8, v0 = 1.5, t = 3.0;
  const FrictionalStepper stepper(cart_friction(0.0, b));
  const JointState end = run(stepper, {0.0, v0, 0.0, 0.0}, t, 1e-3, block_and_wheel(0.0));
  const double decay = std::exp(-b * t / kMass);
  EXPECT_NEAR(end.x_dot, v0 * decay, 1e-13);
  EXPECT_NEAR(end.x, v0 * kMass / b * (1.0 - decay), 1e-13);
}

TEST(FrictionalStepper, SlidesToAStopAndSticks) {
  // Decelerates at f/M, stops at t* = v0 M / f after v0² M / (2 f), then stays.
  const double f = 0.5, v0 = 1.0;
  const FrictionalStepper stepper(cart_friction(f));
  JointDynamicsForces forces;
  const JointState end = run(stepper, {0.0, v0, 0.0, 0.0}, 6.0, 1e-3, block_and_wheel(0.0), &forces);
  EXPECT_NEAR(end.x, v0 * v0 * kMass / (2 * f), 1e-12);
  EXPECT_EQ(end.x_dot, 0.0);
  EXPECT_TRUE(forces.stuck[0]);
  EXPECT_EQ(forces.friction[0], 0.0);
  // Halfway through the slide: still slipping, friction opposing the motion.
  const JointState mid = run(stepper, {0.0, v0, 0.0, 0.0}, 1.0, 1e-3, block_and_wheel(0.0), &forces);
  EXPECT_NEAR(mid.x_dot, v0 - f / kMass * 1.0, 1e-13);
  EXPECT_FALSE(forces.stuck[0]);
  EXPECT_EQ(forces.friction[0], -f);
}

TEST(FrictionalStepper, AForceBelowFrictionHoldsTheJointWithTheOppositeForce) {
  const FrictionalStepper stepper(cart_friction(0.5));
  JointDynamicsForces forces;
  const JointState end = run(stepper, {0.2, 0.0, 0.0, 0.0}, 1.0, 1e-3, block_and_wheel(0.3), &forces);
  EXPECT_EQ(end.x, 0.2);
  EXPECT_EQ(end.x_dot, 0.0);
  EXPECT_TRUE(forces.stuck[0]);
  EXPECT_NEAR(forces.friction[0], -0.3, 1e-15);
}

TEST(FrictionalStepper, AForceAboveFrictionBreaksAwayFromRest) {
  const double F = 0.8, f = 0.5, t = 2.0;
  const FrictionalStepper stepper(cart_friction(f));
  const JointState end = run(stepper, {0.0, 0.0, 0.0, 0.0}, t, 1e-3, block_and_wheel(-F));
  EXPECT_NEAR(end.x, -0.5 * (F - f) / kMass * t * t, 1e-13);
  EXPECT_NEAR(end.x_dot, -(F - f) / kMass * t, 1e-13);
}

TEST(FrictionalStepper, ReversesWhereTheVelocityCrossesZero) {
  // Moving at -1 m/s against a +1 N force: decelerates at (F + f)/M until t* = M/(F + f), then,
  // F > f, accelerates back at (F - f)/M. The crossing inside a step is located, not rounded.
  const double F = 1.0, f = 0.5, v0 = -1.0, t = 2.0;
  const FrictionalStepper stepper(cart_friction(f));
  const double t_stop = -v0 * kMass / (F + f);
  const double x_stop = v0 * t_stop + 0.5 * (F + f) / kMass * t_stop * t_stop;
  for (const double h : {1e-3, 7.3e-4}) {  // with t* on and off the step grid
    const JointState end = run(stepper, {0.0, v0, 0.0, 0.0}, t, h, block_and_wheel(F));
    const double t_end = h * static_cast<double>(std::lround(t / h));
    EXPECT_NEAR(end.x, x_stop + 0.5 * (F - f) / kMass * (t_end - t_stop) * (t_end - t_stop), 1e-12) << h;
    EXPECT_NEAR(end.x_dot, (F - f) / kMass * (t_end - t_stop), 1e-12) << h;
  }
}

TEST(FrictionalStepper, FrictionOnBothJointsActsOnEach) {
  JointDynamics d;
  d.friction = {0.5, 0.1};
  const FrictionalStepper stepper(d);
  JointDynamicsForces forces;
  // The wheel spins down in v0 J / f = 2.5 s; the block is held by its friction.
  const JointState end = run(stepper, {0.0, 0.0, 0.0, 0.5}, 3.0, 1e-3, block_and_wheel(0.4), &forces);
  EXPECT_NEAR(end.theta, 0.5 * 0.5 * kWheelInertia / (2 * 0.1), 1e-12);
  EXPECT_EQ(end.x, 0.0);
  EXPECT_TRUE(forces.stuck[0]);
  EXPECT_TRUE(forces.stuck[1]);
}

// ---- The plants ------------------------------------------------------------------------------

const char* const kDampedModel = "tests/data/urdf/accepted/joint_damping_friction.urdf";

BulletPlantConfig bullet_rk4() {
  BulletPlantConfig config;
  config.integrator = BulletIntegrator::rk4;
  return config;
}

TEST(JointDynamicsInPlants, BulletRk4FollowsTheClosedFormWithDampingAndFriction) {
  // Same stepper over two formulations of the same dynamics (Featherstone vs Lagrange): they agree
  // to round-off growth, like the frictionless plants (1e-10 rad over 5 s).
  const ModelDescription model = load_model(kDampedModel);
  for (const double push : {0.0, 0.1, 1.0}) {  // below, near and above the cart's 0.2 N friction
    BulletPlant bullet(model, bullet_rk4());
    AnalyticPlant closed_form(model, AnalyticPlantConfig{});
    PlantInput input;
    input.cart_force = push;
    const TrajectoryDeviation deviation =
        compare_trajectories(bullet, closed_form, {0.0, 0.0, 0.3, 0.0}, input, 5.0);
    EXPECT_LT(deviation.max_abs_theta, 1e-9) << push;
    EXPECT_LT(deviation.max_abs_x, 1e-9) << push;
    const JointDynamicsForces a = bullet.joint_dynamics_forces(), b = closed_form.joint_dynamics_forces();
    EXPECT_NEAR(a.friction[0], b.friction[0], 1e-9);
    EXPECT_EQ(a.stuck, b.stuck);
  }
}

TEST(JointDynamicsInPlants, TheCartSticksUnderAPushBelowItsFrictionInBothPlants) {
  // Pole hanging at rest: the cart's 0.2 N friction holds a 0.15 N push.
  const ModelDescription model = load_model(kDampedModel);
  BulletPlant bullet(model, bullet_rk4());
  AnalyticPlant closed_form(model, AnalyticPlantConfig{});
  PlantInput input;
  input.cart_force = 0.15;
  for (Plant* plant : {static_cast<Plant*>(&bullet), static_cast<Plant*>(&closed_form)}) {
    plant->set_state({0.0, 0.0, std::numbers::pi, 0.0});
    for (int k = 0; k < 1000; ++k) plant->step(input);
    EXPECT_EQ(plant->state().x, 0.0) << plant->name();
    EXPECT_TRUE(plant->joint_dynamics_forces().stuck[0]) << plant->name();
    EXPECT_NEAR(plant->joint_dynamics_forces().friction[0], -0.15, 1e-12) << plant->name();
  }
}

TEST(JointDynamicsInPlants, DampingDissipatesEnergyAtTheRateItPredicts) {
  // dE/dt = -b_x ẋ² - b_θ θ̇² (friction adds -f|q̇|): integrate the predicted loss along the run.
  const ModelDescription model = load_model(kDampedModel);
  AnalyticPlant plant(model, AnalyticPlantConfig{1e-4, {0, 0, -9.8}});
  plant.set_state({0.0, 0.0, 2.5, 0.0});
  const JointDynamics d = joint_dynamics_of(model);
  const double start = plant.total_energy();
  double predicted_loss = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const JointState before = plant.state();
    plant.step({});
    const JointState after = plant.state();
    auto power = [&](const JointState& q) {
      return d.damping[0] * q.x_dot * q.x_dot + d.damping[1] * q.theta_dot * q.theta_dot +
             d.friction[0] * std::abs(q.x_dot) + d.friction[1] * std::abs(q.theta_dot);
    };
    predicted_loss += 0.5 * plant.dt() * (power(before) + power(after));
  }
  EXPECT_GT(predicted_loss, 0.1);
  EXPECT_NEAR(start - plant.total_energy(), predicted_loss, 1e-3 * predicted_loss);
}

TEST(JointDynamicsInPlants, BulletSemiImplicitConvergesToTheClosedFormAtFirstOrder) {
  // Semi-implicit Euler: damping explicit (from the step's starting velocity), friction by
  // Bullet's velocity motors; both first order, so 10x smaller steps give ~10x smaller error.
  const ModelDescription model = load_model(kDampedModel);
  double errors[2];
  int i = 0;
  for (const double dt : {1e-3, 1e-4}) {
    BulletPlantConfig config;
    config.dt = dt;
    BulletPlant bullet(model, config);
    AnalyticPlant reference(model, AnalyticPlantConfig{1e-4, {0, 0, -9.8}});
    PlantInput input;
    input.cart_force = 0.5;
    errors[i++] = compare_trajectories(bullet, reference, {0.0, 0.0, 0.3, 0.0}, input, 2.0).max_abs_theta;
  }
  EXPECT_LT(errors[0], 0.05);
  EXPECT_LT(errors[1], 0.2 * errors[0]) << "1 ms: " << errors[0] << ", 0.1 ms: " << errors[1];
}

}  // namespace
}  // namespace cartpole
