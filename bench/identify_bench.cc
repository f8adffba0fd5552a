// Speed and accuracy of `cartpole identify` on the acceptance rig of issue 21
// (bench/identify_rig.yaml: 20 s at 1 kHz, a true model the identifier is not told, encoder
// quantization, noise, a 2 ms delay, Coulomb friction on both joints), recorded on Bullet here
// with the scenario's LQR plus a PRBS force (the excitation an experiment design superimposes),
// and identified from models/cartpole.urdf with the default fit (cart.mass, pole.com,
// pole.inertia, both dampings, both frictions) and the delay searched: 8 parameters, one core.
//
//   identify_bench              one seed: wall and CPU time of identify(), Ceres iterations, time
//                               per iteration; target <= 10 s
//   identify_bench --seeds N    seed 1's timing as above, and over seeds 1..N: per quantity the truth, how often it lies inside its
//                               95 % interval, mean and max relative error, the delays found;
//                               targets of issue 21 (1 % / 5 % / 10 %, >= 19 of 20 inside)
//   --keep DIR                  keep the rigs and the identify outputs in DIR
//   --set KEY=VALUE             an override of the rig (diagnosis: plant.engine=analytic, ...)
//   --prbs A,HOLD               the excitation's amplitude [N] and hold [s] (default 5,0.1)
//   --segment S                 identify's multiple-shooting segment length (default 0.25 s)
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"
#include "src/identify/identification.h"
#include "src/identify/identification_outputs.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {
namespace fs = std::filesystem;

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The scenario's own controller plus a pseudo-random binary sequence on the force: ±amplitude,
// changing sign with probability 1/2 every `hold` seconds (a spectrum flat up to ~1/(2·hold)).
class PrbsExcitedController final : public Controller {
 public:
  PrbsExcitedController(std::unique_ptr<Controller> inner, double amplitude, double hold, unsigned seed)
      : inner_(std::move(inner)), amplitude_(amplitude), hold_(hold), seed_(seed) {
    names_ = inner_->channel_names();
    names_.push_back("excitation");
    reset();
  }
  std::string type() const override { return inner_->type(); }
  void reset() override {
    inner_->reset();
    rng_.seed(seed_);
    level_ = amplitude_;
    next_switch_ = hold_;
  }
  double update(const SensedState& sensed) override {
    while (sensed.t >= next_switch_ - 1e-9) {
      if (rng_() & 1u) level_ = -level_;
      next_switch_ += hold_;
    }
    return inner_->update(sensed) + level_;
  }
  const std::vector<std::string>& channel_names() const override { return names_; }
  std::vector<double> channel_values() const override {
    std::vector<double> v = inner_->channel_values();
    v.push_back(level_);
    return v;
  }

 private:
  std::unique_ptr<Controller> inner_;
  double amplitude_, hold_;
  unsigned seed_;
  std::mt19937 rng_;
  double level_ = 0.0, next_switch_ = 0.0;
  std::vector<std::string> names_;
};

double g_prbs_amplitude = 5.0;  // N (--prbs A,HOLD)
double g_prbs_hold = 0.1;       // s
double g_segment = 0.25;        // s (--segment), identify's default

// The rig's truth (bench/identify_rig.yaml).
const std::vector<std::pair<std::string, double>> kTruth = {
    {"cart.mass", 0.7},     {"pole.com", 0.45},       {"pole.inertia", 0.012},     {"cart.damping", 0.4},
    {"pole.damping", 0.003}, {"cart.friction", 0.1}, {"pole.friction", 0.0005}};
const std::vector<std::pair<std::string, double>> kCombinations = {
    {"M + m", 0.9}, {"m·l", 0.2 * 0.45}, {"J + m·l²", 0.012 + 0.2 * 0.45 * 0.45}};
constexpr int kTrueDelay = 2;

// The acceptance bound of each quantity's relative error (issue 21).
double bound_of(const std::string& key) {
  if (key.find("damping") != std::string::npos) return 0.05;
  if (key.find("friction") != std::string::npos) return 0.10;
  return 0.01;  // the identifiable combinations (and the mass properties they give with pole.mass fixed)
}

// --set overrides of the rig, for diagnosis (e.g. plant.engine=analytic, sensors.theta.noise_std=0).
std::vector<std::string> g_rig_overrides;

std::string record_rig(const fs::path& directory, unsigned seed) {
  std::vector<std::string> overrides = g_rig_overrides;
  overrides.push_back("seed=" + std::to_string(seed));
  const CompiledScenario scenario = compile_scenario(CARTPOLE_SOURCE_DIR "/bench/identify_rig.yaml", overrides);
  PrbsExcitedController controller(scenario->controller->make(), g_prbs_amplitude, g_prbs_hold, 1000u + seed);
  const ScenarioRun run = run_scenario(scenario, &controller);
  const std::string out = (directory / ("rig" + std::to_string(seed))).string();
  fs::remove_all(out);
  write_run_outputs(run, out);
  return out;
}

struct Measured {
  identify::IdentificationResult result;
  double wall = 0.0, cpu = 0.0;
};

Measured identify_rig(const std::string& rig, const fs::path& out) {
  identify::IdentifyOptions options;
  options.model_path = CARTPOLE_SOURCE_DIR "/models/cartpole.urdf";
  options.logs = {rig};
  options.fit = identify::default_fit_keys();
  options.fit.push_back(identify::kDelayKey);
  options.segment_seconds = g_segment;
  Measured m;
  const auto started = std::chrono::steady_clock::now();
  const double cpu_started = process_cpu_seconds();
  m.result = identify::identify(options);
  m.cpu = process_cpu_seconds() - cpu_started;
  m.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  identify::write_identification(m.result, out.string());
  return m;
}

struct Estimate {
  double value = NAN, standard_error = NAN;
};

std::map<std::string, Estimate> estimates(const identify::IdentificationResult& r) {
  std::map<std::string, Estimate> e;
  for (const identify::ParameterResult& p : r.parameters) {
    if (p.role == identify::ParameterResult::Role::fitted && p.identifiable) e[identify::info(p.key).name] = {p.value, p.standard_error};
  }
  for (const identify::CombinationResult& c : r.combinations) {
    if (c.determined) e[c.name] = {c.value, c.standard_error};
  }
  return e;
}

int run(int argc, char** argv) {
  int seeds = 0;
  std::string keep;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seeds") == 0 && i + 1 < argc) {
      seeds = std::atoi(argv[++i]);
      if (seeds < 1) throw Error("--seeds: expected a whole number >= 1");
    } else if (std::strcmp(argv[i], "--keep") == 0 && i + 1 < argc) {
      keep = argv[++i];
    } else if (std::strcmp(argv[i], "--prbs") == 0 && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%lf,%lf", &g_prbs_amplitude, &g_prbs_hold) != 2 || !(g_prbs_amplitude >= 0.0) || !(g_prbs_hold > 0.0)) {
        throw Error(std::string("--prbs: expected AMPLITUDE,HOLD (N, s), e.g. 5,0.1, got '") + argv[i] + "'");
      }
    } else if (std::strcmp(argv[i], "--segment") == 0 && i + 1 < argc) {
      g_segment = std::atof(argv[++i]);
      if (!(g_segment > 0.0)) throw Error("--segment: expected a duration > 0 s");
    } else if (std::strcmp(argv[i], "--set") == 0 && i + 1 < argc) {
      g_rig_overrides.emplace_back(argv[++i]);
    } else {
      throw Error(std::string("unknown argument '") + argv[i] + "' (expected --seeds N, --keep DIR, --set KEY=VALUE, --prbs A,HOLD, --segment S)");
    }
  }
  const fs::path work = keep.empty() ? fs::temp_directory_path() / ("identify_bench_" + std::to_string(::getpid())) : fs::path(keep);
  fs::create_directories(work);
  std::printf("identify_bench: bench/identify_rig.yaml (20 s at 1 kHz on Bullet, LQR + PRBS %.3g N every %.3g s), "
              "identified from models/cartpole.urdf: %zu parameters (the default fit and input.delay searched), one core\n",
              g_prbs_amplitude, g_prbs_hold, identify::default_fit_keys().size() + 1);
  std::fflush(stdout);
  const auto print_speed = [](const Measured& m) {
    const identify::IdentificationResult& r = m.result;
    const double per_iteration = r.iterations > 0 ? r.solver_seconds / r.iterations : 0.0;
    std::printf("identify wall %.2f s, CPU %.2f s (%zu samples, %zu segments, %zu residuals)\n", m.wall, m.cpu,
                r.experiments.front().samples, r.segments, r.residuals);
    std::printf("Ceres: %d iterations in %.2f s wall (%.2f s CPU), %.1f ms per iteration; %zu delay trials\n", r.iterations,
                r.solver_seconds, r.solver_cpu_seconds, 1e3 * per_iteration, r.delay_trials.size());
    // CPU time: the cost on one core, whatever else the machine runs.
    std::printf("target identify, 20 s of 1 kHz log, 8 parameters, one core <= 10 s: %.2f s CPU (%.2f s wall), %d Ceres iterations, "
                "%.1f ms per iteration: %s\n",
                m.cpu, m.wall, r.iterations, 1e3 * per_iteration, m.cpu <= 10.0 ? "met" : "NOT met");
  };
  if (seeds == 0) {
    const std::string rig = record_rig(work, 1);
    print_speed(identify_rig(rig, work / "fit1"));
  } else {
    std::vector<std::string> keys;
    std::map<std::string, double> truth;
    for (const auto& [k, v] : kCombinations) keys.push_back(k), truth[k] = v;
    for (const auto& [k, v] : kTruth) keys.push_back(k), truth[k] = v;
    std::map<std::string, int> inside, within, reported;
    std::map<std::string, double> error_sum, error_max, z_sum_squares;
    std::vector<int> delays;
    double cpu_max = 0.0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const std::string rig = record_rig(work, static_cast<unsigned>(seed));
      const Measured m = identify_rig(rig, work / ("fit" + std::to_string(seed)));
      if (seed == 1) print_speed(m);
      cpu_max = std::max(cpu_max, m.cpu);
      delays.push_back(m.result.delay_steps);
      const std::map<std::string, Estimate> e = estimates(m.result);
      std::printf("seed %d: delay %d, CPU %.2f s;", seed, m.result.delay_steps, m.cpu);
      for (const std::string& k : keys) {
        const auto it = e.find(k);
        if (it == e.end()) continue;
        const double t = truth[k], error = std::abs(it->second.value - t) / t;
        const double z = (it->second.value - t) / it->second.standard_error;
        ++reported[k];
        inside[k] += std::abs(z) <= 1.959963984540054;
        within[k] += error <= bound_of(k);
        error_sum[k] += error;
        error_max[k] = std::max(error_max[k], error);
        z_sum_squares[k] += z * z;
        std::printf(" %s %+.2f%% (z %+.1f)", k.c_str(), 100.0 * (it->second.value - t) / t, z);
      }
      std::printf("\n");
      std::fflush(stdout);
      if (keep.empty()) fs::remove_all(rig);
    }
    std::printf("\n| quantity | truth | bound | within the bound | inside its 95 %% interval | mean error | max error | RMS z |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    const int needed = static_cast<int>(std::ceil(0.95 * seeds));
    std::vector<std::string> targets;
    for (const std::string& k : keys) {
      const int n = reported[k];
      if (n == 0) {
        std::printf("| %s | %g | %g %% | never reported as identifiable | | | | |\n", k.c_str(), truth[k], 100 * bound_of(k));
        continue;
      }
      std::printf("| %s | %g | %g %% | %d/%d | %d/%d | %.2f %% | %.2f %% | %.2f |\n", k.c_str(), truth[k], 100 * bound_of(k),
                  within[k], seeds, inside[k], seeds, 100 * error_sum[k] / n, 100 * error_max[k], std::sqrt(z_sum_squares[k] / n));
      // The individual mass properties follow from the combinations with pole.mass fixed: shown,
      // not targets (issue 21 bounds the combinations).
      const bool mass_property = k == "cart.mass" || k == "pole.com" || k == "pole.inertia";
      if (mass_property) continue;
      const bool met = n == seeds && within[k] >= needed && inside[k] >= needed;
      char line[400];
      std::snprintf(line, sizeof line,
                    "target identify %s within %g %% and inside its 95 %% interval in >= %d of %d seeds: within %d, inside %d: %s",
                    k.c_str(), 100 * bound_of(k), needed, seeds, within[k], inside[k], met ? "met" : "NOT met");
      targets.push_back(line);
    }
    const int exact = static_cast<int>(std::count(delays.begin(), delays.end(), kTrueDelay));
    std::printf("\ndelays found (truth %d):", kTrueDelay);
    for (int d : delays) std::printf(" %d", d);
    std::printf("\nidentify CPU seconds per seed: at most %.2f\n", cpu_max);
    for (const std::string& t : targets) std::printf("%s\n", t.c_str());
    std::printf("target identify delay exact in %d of %d seeds: %d: %s\n", seeds, seeds, exact, exact == seeds ? "met" : "NOT met");
  }
  if (keep.empty()) fs::remove_all(work);
  return 0;
}

}  // namespace
}  // namespace cartpole

int main(int argc, char** argv) {
  try {
    return cartpole::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "identify_bench: %s\n", e.what());
    return 1;
  }
}
