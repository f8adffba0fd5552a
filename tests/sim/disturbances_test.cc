#include "cartpole/sim/disturbances.h"

#include <gtest/gtest.h>

#include "cartpole/model/urdf_loader.h"
#include "cartpole/plant/analytic_plant.h"

namespace cartpole {
namespace {

const Eigen::Vector3d kGravity(0, 0, -9.8);

TEST(Disturbances, PaperPhiIsTheEquivalentPoleTorqueAtUpright) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  Disturbance phi;
  phi.kind = DisturbanceKind::paper_phi;
  phi.magnitude = 10.0;
  phi.schedule.windows = {{2.5, 7.5}};
  const Disturbances d({phi}, model, kGravity);
  // controller.md: tau = phi m l^2 (4/3 - m/(M+m)) = phi / 19.09 N*m on Table 1.
  EXPECT_NEAR(d.torque_per_unit_phi(), 0.2 * 0.25 * (4.0 / 3.0 - 0.2 / 0.7), 1e-12);
  PlantInput input;
  std::vector<double> magnitudes;
  d.apply(3.0, 1e-3, input, magnitudes);
  ASSERT_EQ(input.link_torques.size(), 1u);
  // The torque produces exactly phi in theta_ddot at theta = 0 (no other input).
  AnalyticPlant plant(model, AnalyticPlantConfig{1e-3, Eigen::Vector3d::Zero()});
  EXPECT_NEAR(plant.accelerations(JointState{}, input)[1], 10.0, 1e-12);
  EXPECT_EQ(magnitudes, std::vector<double>{10.0});
  PlantInput off;
  d.apply(7.5, 1e-3, off, magnitudes);  // windows are half-open
  EXPECT_TRUE(off.link_torques.empty());
  EXPECT_EQ(magnitudes, std::vector<double>{0.0});
}

TEST(Disturbances, ImpulseIsDeliveredOverOneStep) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  Disturbance kick;
  kick.kind = DisturbanceKind::impulse;
  kick.link = model.pole_link;
  kick.point = Eigen::Vector3d(0, 0, 1.0);
  kick.vector = Eigen::Vector3d(0.05, 0, 0);  // N*s
  kick.impulse_time = 1.0005;
  const Disturbances d({kick}, model, kGravity);
  std::vector<double> magnitudes;
  int steps_on = 0;
  double delivered = 0;
  for (int k = 0; k < 2000; ++k) {
    PlantInput input;
    d.apply(k * 1e-3, 1e-3, input, magnitudes);
    for (const PointForce& f : input.point_forces) {
      ++steps_on;
      delivered += f.force.x() * 1e-3;
    }
  }
  EXPECT_EQ(steps_on, 1);
  EXPECT_NEAR(delivered, 0.05, 1e-15);
}

TEST(Disturbances, CartForceUsesTheDisturbanceChannel) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  Disturbance push;
  push.kind = DisturbanceKind::cart_force;
  push.magnitude = 2.0;
  push.schedule.always = true;
  const Disturbances d({push}, model, kGravity);
  PlantInput input;
  std::vector<double> magnitudes;
  d.apply(0.0, 1e-3, input, magnitudes);
  EXPECT_EQ(input.cart_force, 0.0);  // actuation untouched
  ASSERT_EQ(input.point_forces.size(), 1u);
  EXPECT_EQ(input.point_forces[0].link, model.cart_link);
  EXPECT_DOUBLE_EQ(input.point_forces[0].force.x(), 2.0);
}

}  // namespace
}  // namespace cartpole
