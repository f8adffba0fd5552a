// Prints how far each plant configuration drifts from the exact solution of models/cartpole.urdf:
// max |theta error| over a 5 s free swing from theta0 = 0.1 rad and over a 2 s constant 1 N cart
// push from rest. The reference is the closed-form plant (RK4) at 10 µs, whose own error is
// ~1e4 times below its 0.1 ms error. Usage: plant_accuracy_table [model.urdf]
#include <cstdio>
#include <memory>
#include <string>

#include "cartpole/model/urdf_loader.h"
#include "src/plant/analytic_plant.h"
#include "src/plant/bullet_plant.h"
#include "src/plant/plant_comparison.h"

namespace {

using namespace cartpole;

constexpr double kReferenceDt = 1e-5;  // s

struct Row {
  std::string plant;
  double dt;
};

double theta_error(const ModelDescription& model, const Row& row, bool push) {
  const Eigen::Vector3d gravity(0, 0, -9.8);
  std::unique_ptr<Plant> plant;
  if (row.plant == "analytic rk4") {
    plant = std::make_unique<AnalyticPlant>(model, AnalyticPlantConfig{row.dt, gravity});
  } else {
    const BulletIntegrator integrator =
        row.plant == "bullet rk4" ? BulletIntegrator::rk4 : BulletIntegrator::semi_implicit;
    plant = std::make_unique<BulletPlant>(model, BulletPlantConfig{row.dt, gravity, integrator});
  }
  AnalyticPlant reference(model, AnalyticPlantConfig{kReferenceDt, gravity});
  PlantInput input;
  input.cart_force = push ? 1.0 : 0.0;
  const JointState start = push ? JointState{} : JointState{0, 0, 0.1, 0};
  return compare_trajectories(*plant, reference, start, input, push ? 2.0 : 5.0).max_abs_theta;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(CARTPOLE_SOURCE_DIR) + "/models/cartpole.urdf";
  try {
    const ModelDescription model = load_model(path);
    std::printf("model %s, reference: closed-form RK4 at %g s\n\n", path.c_str(), kReferenceDt);
    std::printf("| plant / integrator    | dt     | max |theta err| free swing 5 s | max |theta err| 1 N push 2 s |\n");
    std::printf("|-----------------------|--------|-------------------------------|-----------------------------|\n");
    const Row rows[] = {{"bullet semi_implicit", 1e-3}, {"bullet semi_implicit", 1e-4},
                        {"bullet rk4", 1e-3},           {"bullet rk4", 1e-4},
                        {"analytic rk4", 1e-3},         {"analytic rk4", 1e-4}};
    for (const Row& row : rows) {
      std::printf("| %-21s | %-6g | %29.3e | %27.3e |\n", row.plant.c_str(), row.dt,
                  theta_error(model, row, false), theta_error(model, row, true));
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "plant_accuracy_table: %s\n", error.what());
    return 1;
  }
  return 0;
}
