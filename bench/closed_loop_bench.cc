// Cost of the closed loop against raw plant stepping, measured in the same run (issue 4 target:
// the loop costs <= 1.25x raw Bullet stepping), and the real-time factor of the 20 s paper case 2
// end to end without video (model load, plant build, simulation, metrics).
//
// Each iteration simulates 2 s at 1 ms on the Table 1 model with the Bullet RK4 plant (the paper
// scenarios' default): "raw" steps the plant with a PD force; "closed loop" is the simulator with
// ideal sensors, PCT-RBFN at 1 kHz, the paper's disturbance and the tape.
//
// The overhead split into its parts, in the same run (the issue-25 target is the PCT-RBFN loop):
// "...Pd" is the same loop with the stateless PD baseline in place of PCT-RBFN (what the loop costs
// without the paper's controller), "...Undisturbed" the PCT-RBFN loop without the disturbance (whose
// force the plant applies inside its step, which the raw baseline never does).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

#include "controllers/baselines/pd_controller.h"
#include "controllers/pct_rbfn/pct_rbfn_controller.h"
#include "cartpole/model/urdf_loader.h"
#include "src/plant/bullet_plant.h"
#include "cartpole/run/scenario_run.h"
#include "src/sim/simulator.h"
#include "src/scenario/scenario.h"

namespace {

using namespace cartpole;

constexpr int kStepsPerIteration = 2000;

const ModelDescription& table1_model() {
  static const ModelDescription model = load_model(std::string(CARTPOLE_SOURCE_DIR) + "/models/cartpole.urdf");
  return model;
}

BulletPlantConfig plant_config(BulletIntegrator integrator) {
  return BulletPlantConfig{1e-3, {0, 0, -9.8}, integrator};
}

void raw_stepping(benchmark::State& state, BulletIntegrator integrator) {
  BulletPlant plant(table1_model(), plant_config(integrator));
  PlantInput input;
  for (auto _ : state) {
    plant.set_state({0, 0, 0.2, 0});
    for (int k = 0; k < kStepsPerIteration; ++k) {
      const JointState q = plant.state();
      input.cart_force = 25.0 * q.theta + 4.0 * q.theta_dot;
      plant.step(input);
    }
    benchmark::DoNotOptimize(plant.state());
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kStepsPerIteration,
                                                 benchmark::Counter::kIsRate);
}

enum class LoopController { pct_rbfn, pd };

void closed_loop(benchmark::State& state, BulletIntegrator integrator, LoopController kind = LoopController::pct_rbfn,
                 bool disturbed = true) {
  BulletPlant plant(table1_model(), plant_config(integrator));
  std::vector<DisturbanceSpec> disturbance;
  if (disturbed) {
    disturbance.push_back(
        parse_disturbance("{kind: paper_phi, label: phi, phi: 10, windows: [[0.5, 1.5]]}", "closed_loop_bench", 2.0));
  }
  const Disturbances disturbances(std::move(disturbance), table1_model(), {0, 0, -9.8});
  SimulationConfig config;
  config.duration = kStepsPerIteration * 1e-3;
  for (auto _ : state) {
    Sensors sensors(SensorsConfig{}, 1e-3, 1);
    Actuator actuator(ActuatorConfig{});
    PctRbfnController pct_rbfn(PctRbfnConfig{});
    PdController pd(PdConfig{25.0, 4.0, 0.0, 0.0});  // the raw baseline's force law
    Controller& controller = kind == LoopController::pd ? static_cast<Controller&>(pd) : pct_rbfn;
    Simulator simulator(plant, sensors, controller, actuator, disturbances, config);
    const RunResult result = simulator.run({0, 0, 0.2, 0});
    // Every variant simulates the whole 2 s, or the comparison is not of the same steps.
    if (result.status != RunStatus::completed || result.tape.rows() != kStepsPerIteration + 1) {
      state.SkipWithError("the closed loop did not complete its 2 s");
      break;
    }
    benchmark::DoNotOptimize(result.tape.rows());
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kStepsPerIteration,
                                                 benchmark::Counter::kIsRate);
}

void BM_RawBulletRk4(benchmark::State& state) { raw_stepping(state, BulletIntegrator::rk4); }
void BM_ClosedLoopBulletRk4(benchmark::State& state) { closed_loop(state, BulletIntegrator::rk4); }
void BM_RawBulletSemiImplicit(benchmark::State& state) { raw_stepping(state, BulletIntegrator::semi_implicit); }
void BM_ClosedLoopBulletSemiImplicit(benchmark::State& state) { closed_loop(state, BulletIntegrator::semi_implicit); }
void BM_ClosedLoopBulletRk4Pd(benchmark::State& state) {
  closed_loop(state, BulletIntegrator::rk4, LoopController::pd);
}
void BM_ClosedLoopBulletSemiImplicitPd(benchmark::State& state) {
  closed_loop(state, BulletIntegrator::semi_implicit, LoopController::pd);
}
void BM_ClosedLoopBulletRk4Undisturbed(benchmark::State& state) {
  closed_loop(state, BulletIntegrator::rk4, LoopController::pct_rbfn, false);
}
void BM_ClosedLoopBulletSemiImplicitUndisturbed(benchmark::State& state) {
  closed_loop(state, BulletIntegrator::semi_implicit, LoopController::pct_rbfn, false);
}

void BM_PaperCase2EndToEnd(benchmark::State& state) {
  const CompiledScenario scenario = compile_scenario(std::string(CARTPOLE_SOURCE_DIR) + "/scenarios/paper_case2.yaml");
  for (auto _ : state) {
    const ScenarioRun run = run_scenario(scenario);
    benchmark::DoNotOptimize(run.metrics.value("theta_rms"));
  }
  // Simulated seconds per wall-clock second.
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * scenario->duration, benchmark::Counter::kIsRate);
}

BENCHMARK(BM_RawBulletRk4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopBulletRk4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RawBulletSemiImplicit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopBulletSemiImplicit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopBulletRk4Pd)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopBulletSemiImplicitPd)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopBulletRk4Undisturbed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopBulletSemiImplicitUndisturbed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperCase2EndToEnd)->Unit(benchmark::kMillisecond);

class CounterCollector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      for (const auto& [name, counter] : run.counters) values[run.benchmark_name() + "/" + name] = counter.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> values;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  CounterCollector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();
  // With --benchmark_repetitions, the median of the repetitions (the bench report's figure), else
  // the one run.
  auto value = [&](const std::string& benchmark, const std::string& counter) {
    for (const std::string& key : {benchmark + "_median/" + counter, benchmark + "/" + counter}) {
      const auto it = collector.values.find(key);
      if (it != collector.values.end()) return it->second;
    }
    return 0.0;
  };
  std::printf("\n%-14s %16s %16s %12s %14s %14s\n", "integrator", "raw steps/s", "loop steps/s", "loop cost",
              "PD loop cost", "undisturbed");
  for (const char* integrator : {"Rk4", "SemiImplicit"}) {
    const double raw = value(std::string("BM_RawBullet") + integrator, "steps/s");
    const double loop = value(std::string("BM_ClosedLoopBullet") + integrator, "steps/s");
    const double pd = value(std::string("BM_ClosedLoopBullet") + integrator + "Pd", "steps/s");
    const double undisturbed = value(std::string("BM_ClosedLoopBullet") + integrator + "Undisturbed", "steps/s");
    if (raw > 0 && loop > 0) {
      std::printf("%-14s %16.0f %16.0f %11.2fx %13.2fx %13.2fx  (target <= 1.25x for the loop cost)\n", integrator,
                  raw, loop, raw / loop, pd > 0 ? raw / pd : 0.0, undisturbed > 0 ? raw / undisturbed : 0.0);
    }
  }
  const double rtf = value("BM_PaperCase2EndToEnd", "real_time_factor");
  if (rtf > 0) std::printf("paper_case2 (20 s, Bullet RK4, no video): %.0fx real time\n", rtf);
  return 0;
}
