// Raw stepping rate at 1 ms of the Bullet plant (semi-implicit Euler and RK4, each stepped
// directly and through the whole btMultiBodyDynamicsWorld pipeline) and of the closed-form plant,
// each step reading the state and applying a simple feedback force (what the simulator does every
// physics step). Prints steps/s, the ratio against the Bullet semi-implicit world-pipeline
// baseline measured in the same run, and the issue-25 targets as ratios of the same run:
//   - direct semi-implicit >= 2x the world pipeline's semi-implicit step;
//   - RK4 on a damped, frictional model (cart damping 0.5, friction 0.2, pole damping 0.002)
//     >= 0.9x the frictionless model's RK4 step.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "cartpole/model/urdf_loader.h"
#include "src/plant/analytic_plant.h"
#include "src/plant/bullet_plant.h"

namespace {

using namespace cartpole;

const ModelDescription& table1_model() {
  static const ModelDescription model = load_model(std::string(CARTPOLE_SOURCE_DIR) + "/models/cartpole.urdf");
  return model;
}

// The lab model: Table 1 with cart damping 0.5 N·s/m and friction 0.2 N, pole damping
// 0.002 N·m·s/rad.
const ModelDescription& damped_frictional_model() {
  static const ModelDescription model = [] {
    ModelDescription m = table1_model();
    Joint& cart = m.joints.at(static_cast<size_t>(m.cart_joint));
    Joint& pole = m.joints.at(static_cast<size_t>(m.pole_joint));
    cart.damping = 0.5;
    cart.friction = 0.2;
    pole.damping = 0.002;
    return m;
  }();
  return model;
}

BulletPlantConfig bullet_config(BulletIntegrator integrator, bool direct) {
  BulletPlantConfig config{1e-3, {0, 0, -9.8}, integrator};
  config.direct_stepping = direct;
  return config;
}

// Keeps the pole up for a while (PD on theta, saturated); restarts every 2 s of simulated time so
// the run never drifts into a different regime.
void step_with_feedback(benchmark::State& state, Plant& plant) {
  const JointState start{0, 0, 0.05, 0};
  plant.set_state(start);
  PlantInput input;
  long steps = 0;
  for (auto _ : state) {
    const JointState q = plant.state();
    input.cart_force = std::clamp(25.0 * q.theta + 4.0 * q.theta_dot + 0.5 * q.x + 1.0 * q.x_dot, -10.0, 10.0);
    plant.step(input);
    if (++steps % 2000 == 0) plant.set_state(start);
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_BulletSemiImplicit(benchmark::State& state) {
  BulletPlant plant(table1_model(), bullet_config(BulletIntegrator::semi_implicit, true));
  step_with_feedback(state, plant);
}
void BM_BulletSemiImplicitWorld(benchmark::State& state) {
  BulletPlant plant(table1_model(), bullet_config(BulletIntegrator::semi_implicit, false));
  step_with_feedback(state, plant);
}
void BM_BulletRk4(benchmark::State& state) {
  BulletPlant plant(table1_model(), bullet_config(BulletIntegrator::rk4, true));
  step_with_feedback(state, plant);
}
void BM_BulletRk4World(benchmark::State& state) {
  BulletPlant plant(table1_model(), bullet_config(BulletIntegrator::rk4, false));
  step_with_feedback(state, plant);
}
void BM_BulletRk4DampedFrictional(benchmark::State& state) {
  BulletPlant plant(damped_frictional_model(), bullet_config(BulletIntegrator::rk4, true));
  step_with_feedback(state, plant);
}
void BM_AnalyticRk4(benchmark::State& state) {
  AnalyticPlant plant(table1_model(), AnalyticPlantConfig{1e-3, {0, 0, -9.8}});
  step_with_feedback(state, plant);
}

BENCHMARK(BM_BulletSemiImplicitWorld);
BENCHMARK(BM_BulletSemiImplicit);
BENCHMARK(BM_BulletRk4World);
BENCHMARK(BM_BulletRk4);
BENCHMARK(BM_BulletRk4DampedFrictional);
BENCHMARK(BM_AnalyticRk4);

// Collects steps/s per benchmark while printing the usual console report.
class RateCollector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const auto counter = run.counters.find("steps/s");
      if (counter != run.counters.end() && !run.error_occurred) rates[run.benchmark_name()] = counter->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> rates;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RateCollector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();
  const auto baseline = collector.rates.find("BM_BulletSemiImplicitWorld");
  std::printf("\n%-24s %14s %12s\n", "plant (1 ms step)", "steps/s", "vs baseline");
  for (const auto& [name, rate] : collector.rates) {
    if (baseline != collector.rates.end()) {
      std::printf("%-24s %14.0f %11.2fx\n", name.c_str(), rate, rate / baseline->second);
    } else {
      std::printf("%-24s %14.0f %12s\n", name.c_str(), rate, "n/a");
    }
  }
  std::printf("baseline: BM_BulletSemiImplicitWorld (the world pipeline), same run\n");
  auto target = [&](const char* what, const char* numerator, const char* denominator, double at_least) {
    const auto n = collector.rates.find(numerator), d = collector.rates.find(denominator);
    if (n == collector.rates.end() || d == collector.rates.end()) {
      std::printf("target %s: not measured\n", what);
      return;
    }
    const double ratio = n->second / d->second;
    std::printf("target %s: %.2fx (%s / %s, target >= %.2fx): %s\n", what, ratio, numerator, denominator, at_least,
                ratio >= at_least ? "met" : "NOT met");
  };
  target("semi-implicit direct vs world", "BM_BulletSemiImplicit", "BM_BulletSemiImplicitWorld", 2.0);
  target("damped frictional RK4 vs frictionless RK4", "BM_BulletRk4DampedFrictional", "BM_BulletRk4", 0.9);
  return 0;
}
