// Speed of validation campaigns (src/campaign/), every figure a ratio against a baseline measured
// in the same run (the machine is shared: absolute times are noise, ratios are not):
//
//   1. Per-run overhead of run_campaign() (1 worker, keep-telemetry none, into a temp directory)
//      over the simulator's own cost of the same runs. "The simulator's own cost" of run i is
//      run_scenario(scenario_i) — plant and controller construction, the 20 s simulation and the
//      metrics — with scenario_i (campaign.compile_run(plan_run(i).overrides())) compiled before
//      the timing. The campaign does everything else on top: plan_run, deriving the run's compiled
//      scenario from the base compiled once (overrides on the file's text, validation; no file is
//      read again), the pass verdict and the SQLite commit of the row. Both sides run the same N
//      runs, alternated, repeated; medians of wall and CPU time. Target <= 2 %. For comparison it
//      also times compiling each run from the files afresh (compile_scenario(base, overrides)).
//   2. 2 workers vs 1 worker on the same campaign (speedup, target >= 1.85x on 2 cores), and the
//      peak RSS (VmHWM, in a fresh child process) of 50 runs vs 200 runs: flat in the number of
//      runs, since nothing accumulates per run.
//   3. The 1,000-run Monte Carlo of paper case 1 (bench/paper_case1_mc.yaml: initial angle and
//      sensor noise) on the Bullet plant and on the closed-form plant (paper_case1_mc_analytic.yaml),
//      2 workers: runs per second. --quick measures shard 1/10 (100 runs) and extrapolates.
//   4. A search axis (issue 22): the runs per point a boundary to 1 % of its bracket takes
//      (tests/data/campaigns/search_gain_lqr.yaml: the lower boundary of LQR's force gain in [0, 1],
//      tolerance 0.01, two initial angles, closed-form plant, 4 s runs), against the 101 runs per
//      point of a grid of the same resolution. A count, not a time: the same on any machine.
//
//   build/bench/bench/campaign_bench [--quick] [--reps R] [--runs N] [--skip-mc] [--only overhead[-bullet|-analytic]|search]
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "src/campaign/campaign_database.h"
#include "cartpole/campaign/campaign_file.h"
#include "cartpole/campaign/campaign_runner.h"
#include "src/campaign/run_plan.h"
#include "src/campaign/campaign_summary.h"
#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"
#include "src/scenario/scenario.h"

extern char** environ;

namespace cartpole {
namespace {
namespace fs = std::filesystem;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timing {
  double wall = 0.0, cpu = 0.0;
};
template <typename F>
Timing timed(F&& f) {
  const double cpu0 = process_cpu_seconds();
  const auto t0 = Clock::now();
  f();
  return {seconds_since(t0), process_cpu_seconds() - cpu0};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

long vm_hwm_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

std::string source(const std::string& relative) { return std::string(CARTPOLE_SOURCE_DIR) + "/" + relative; }

// A campaign of the first `runs` runs of `file` (samples = runs: the file has random axes only).
// Written as a file of its own (base made absolute), so that its database records what it runs:
// a database whose run count disagrees with its campaign text is refused as damaged.
Campaign campaign_of(const std::string& file, long long runs) {
  if (runs <= 0) return load_campaign(file);
  std::ifstream in(file);
  std::string text, line;
  const std::string directory = fs::path(file).parent_path().string();
  while (std::getline(in, line)) {
    if (line.rfind("samples:", 0) == 0) line = "samples: " + std::to_string(runs);
    if (line.rfind("base: ", 0) == 0) line = "base: " + (fs::path(directory) / line.substr(6)).lexically_normal().string();
    text += line + "\n";
  }
  const fs::path copy = fs::temp_directory_path() / ("campaign_bench_" + std::to_string(::getpid()) + "_" +
                                                     std::to_string(runs) + "_" + fs::path(file).filename().string());
  std::ofstream(copy) << text;
  Campaign campaign = load_campaign(copy.string());
  fs::remove(copy);
  return campaign;
}

class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(fs::temp_directory_path() / ("campaign_bench_" + std::to_string(::getpid()) + "_" + tag)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

Timing run_campaign_timed(const Campaign& campaign, int workers, const std::string& tag, int shard = 1, int shards = 1) {
  TempDir out(tag);
  CampaignRunOptions options;
  options.out = out.str();
  options.workers = workers;
  options.keep = KeepTelemetry::none;
  options.shard = shard;
  options.shards = shards;
  return timed([&] { run_campaign(campaign, options); });
}

// 1. Campaign (1 worker) vs the simulator's own cost of the same runs.
void overhead(const Campaign& campaign, int reps) {
  const long long n = campaign.runs();
  std::vector<CompiledScenario> scenarios;
  for (long long i = 0; i < n; ++i) scenarios.push_back(campaign.compile_run(plan_run(campaign, i).overrides(campaign, false)));
  // Sanity: the campaign's rows are the direct runs' metrics, bit for bit.
  {
    TempDir out("check");
    CampaignRunOptions options;
    options.out = out.str();
    options.workers = 1;
    options.keep = KeepTelemetry::none;
    run_campaign(campaign, options);
    const std::vector<RunRecord> rows = CampaignDatabase::open_existing(out.str()).records();
    for (long long i = 0; i < n; ++i) {
      const ScenarioRun direct = run_scenario(scenarios[static_cast<size_t>(i)]);
      if (rows[static_cast<size_t>(i)].metrics != direct.metrics.values) {
        throw Error("campaign row " + std::to_string(i) + " differs from the direct run");
      }
    }
  }
  std::vector<double> direct_wall, direct_cpu, campaign_wall, campaign_cpu, ratio_wall, ratio_cpu, load_cpu, fresh_cpu;
  for (int r = 0; r < reps; ++r) {
    // What the campaign adds first: each run's scenario (plan_run + compile_run from the base).
    load_cpu.push_back(timed([&] {
                         for (long long i = 0; i < n; ++i) {
                           const CompiledScenario s = campaign.compile_run(plan_run(campaign, i).overrides(campaign, false));
                           if (s->duration <= 0) throw Error("bad scenario");
                         }
                       }).cpu);
    // The same from the files afresh (what a campaign did before it compiled its base once).
    fresh_cpu.push_back(timed([&] {
                          for (long long i = 0; i < n; ++i) {
                            std::vector<std::string> all = campaign.base_overrides;
                            for (const std::string& o : plan_run(campaign, i).overrides(campaign, false)) all.push_back(o);
                            const CompiledScenario s = compile_scenario(campaign.base, all);
                            if (s->duration <= 0) throw Error("bad scenario");
                          }
                        }).cpu);
    const Timing d = timed([&] {
      for (const CompiledScenario& s : scenarios) {
        const ScenarioRun run = run_scenario(s);
        if (run.result.tape.rows() == 0) throw Error("empty run");
      }
    });
    const Timing c = run_campaign_timed(campaign, 1, "overhead");
    direct_wall.push_back(d.wall);
    direct_cpu.push_back(d.cpu);
    campaign_wall.push_back(c.wall);
    campaign_cpu.push_back(c.cpu);
    ratio_wall.push_back(c.wall / d.wall);
    ratio_cpu.push_back(c.cpu / d.cpu);
    std::printf("  rep %d: direct %.3f s (cpu %.3f), campaign %.3f s (cpu %.3f): %+.2f %% wall, %+.2f %% cpu\n", r + 1,
                d.wall, d.cpu, c.wall, c.cpu, 100.0 * (c.wall / d.wall - 1.0), 100.0 * (c.cpu / d.cpu - 1.0));
    std::fflush(stdout);
  }
  const double per_run_direct = median(direct_wall) / static_cast<double>(n);
  const double per_run_campaign = median(campaign_wall) / static_cast<double>(n);
  std::printf("  %lld runs x %d reps: simulator's own cost %.1f ms/run, campaign %.1f ms/run (median wall)\n", n, reps,
              1e3 * per_run_direct, 1e3 * per_run_campaign);
  std::printf("  campaign overhead per run: %+.2f %% wall, %+.2f %% cpu (median of per-rep ratios; target <= 2 %%)\n",
              100.0 * (median(ratio_wall) - 1.0), 100.0 * (median(ratio_cpu) - 1.0));
  std::printf("  of which plan_run + compile_run (from the base compiled once): %.3f ms cpu/run = %.2f %% of the "
              "simulator's own cpu cost\n",
              1e3 * median(load_cpu) / static_cast<double>(n), 100.0 * median(load_cpu) / median(direct_cpu));
  std::printf("  (compiling each run from the files afresh instead: %.3f ms cpu/run = %.2f %%)\n",
              1e3 * median(fresh_cpu) / static_cast<double>(n), 100.0 * median(fresh_cpu) / median(direct_cpu));
}

// 2a. 2 workers vs 1 worker.
void speedup(const Campaign& campaign, const char* label, int reps) {
  std::vector<double> one, two, ratio;
  for (int r = 0; r < reps; ++r) {
    const Timing t1 = run_campaign_timed(campaign, 1, "w1");
    const Timing t2 = run_campaign_timed(campaign, 2, "w2");
    one.push_back(t1.wall);
    two.push_back(t2.wall);
    ratio.push_back(t1.wall / t2.wall);
  }
  std::printf("  %-9s %lld runs: 1 worker %.2f s, 2 workers %.2f s: speedup %.2fx (median of %d; target >= 1.85x)\n",
              label, campaign.runs(), median(one), median(two), median(ratio), reps);
  std::fflush(stdout);
}

// 2b. Child mode: run `runs` runs with `workers` and print VmHWM before (after a reset) and after.
int memory_child(const std::string& file, long long runs, int workers) {
  const Campaign campaign = campaign_of(file, runs);
  // One run first, so the floor includes what every process has (libraries, the first plant).
  run_campaign_timed(campaign_of(file, 1), 1, "warm");
  { std::ofstream("/proc/self/clear_refs") << "5"; }
  const long floor = vm_hwm_kib();
  run_campaign_timed(campaign, workers, "memory");
  std::printf("%ld %ld\n", floor, vm_hwm_kib());
  return 0;
}

std::pair<long, long> measure_memory(const std::string& self, const std::string& file, long long runs, int workers) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  const std::string r = std::to_string(runs), w = std::to_string(workers);
  std::vector<char*> argv = {const_cast<char*>(self.c_str()), const_cast<char*>("--memory-child"),
                             const_cast<char*>(file.c_str()), const_cast<char*>(r.c_str()),
                             const_cast<char*>(w.c_str()), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ) != 0) throw Error("spawn failed");
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  FILE* in = ::fdopen(fds[0], "r");
  long floor = 0, peak = 0;
  const int got = std::fscanf(in, "%ld %ld", &floor, &peak);
  std::fclose(in);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (got != 2 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) throw Error("the memory child failed");
  return {floor, peak};
}

// 3. Runs per second of the whole Monte Carlo (or shard 1/`shards` of it, extrapolated).
void monte_carlo(const std::string& file, const char* label, int shards) {
  const Campaign campaign = load_campaign(file);
  const Timing t = run_campaign_timed(campaign, 2, "mc", 1, shards);
  const long long done = (campaign.runs() + shards - 1) / shards;
  const double rate = static_cast<double>(done) / t.wall;
  std::printf("  %-9s %lld runs%s with 2 workers in %.1f s: %.2f runs/s (%.0fx real time)%s\n", label, done,
              shards > 1 ? (" (shard 1/" + std::to_string(shards) + ")").c_str() : "", t.wall, rate, rate * 20.0,
              shards > 1 ? (", all " + std::to_string(campaign.runs()) + ": ~" +
                            std::to_string(static_cast<long long>(static_cast<double>(campaign.runs()) / rate)) + " s")
                               .c_str()
                         : "");
  std::fflush(stdout);
}

// 4. The runs per point of a boundary search to 1 % of the bracket.
void search_runs_per_point() {
  const Campaign campaign =
      load_campaign(source("tests/data/campaigns/search_gain_lqr.yaml"), {"plant.engine=analytic", "duration=4"});
  TempDir out("search");
  CampaignRunOptions options;
  options.out = out.str();
  options.workers = 2;
  options.keep = KeepTelemetry::none;
  run_campaign(campaign, options);
  const auto search = campaign_summary(CampaignDatabase::open_existing(out.str()))["search"];
  const double width = search["upper"].get<double>() - search["lower"].get<double>();
  const double grid_runs = width / search["tolerance"].get<double>() + 1.0;
  long long most = 0;
  for (const auto& point : search["points"]) {
    std::printf("  %s: boundary %.6g (%s), %lld runs\n", point["values"].dump().c_str(),
                point.value("boundary", 0.0), point["outcome"].get<std::string>().c_str(),
                point["runs_used"].get<long long>());
    most = std::max(most, point["runs_used"].get<long long>());
  }
  std::printf("  search to 1 %% of the bracket: %lld runs per point at most (planned slots %lld; target <= 10), a grid "
              "of the same resolution %.0f: %.1fx fewer runs\n",
              most, search["probe_slots"].get<long long>(), grid_runs, grid_runs / static_cast<double>(most));
  std::fflush(stdout);
}

int bench(const std::string& self, bool quick, int reps, long long runs, bool skip_mc, const std::string& only) {
  if (only == "search") {
    std::printf("4. boundary search (a search axis)\n");
    search_runs_per_point();
    return 0;
  }
  const std::string bullet = source("bench/paper_case1_mc.yaml");
  const std::string analytic = source("bench/paper_case1_mc_analytic.yaml");
  std::printf("campaign_bench: paper case 1 Monte Carlo (20 s runs at 1 ms), keep-telemetry none, %u cores\n",
              std::thread::hardware_concurrency());
  std::printf("1. campaign (1 worker) vs the simulator's own cost (run_scenario on pre-loaded scenarios)\n");
  if (only.empty() || only == "overhead" || only == "overhead-bullet") {
    std::printf("  Bullet RK4:\n");
    overhead(campaign_of(bullet, runs), reps);
  }
  if (only.empty() || only == "overhead" || only == "overhead-analytic") {
    std::printf("  closed form:\n");
    overhead(campaign_of(analytic, runs), reps);
  }
  if (!only.empty() && only.rfind("overhead", 0) == 0) return 0;

  std::printf("2. 2 workers vs 1 worker, same campaign\n");
  speedup(campaign_of(bullet, quick ? 20 : 40), "Bullet", quick ? 2 : 3);
  speedup(campaign_of(analytic, quick ? 40 : 80), "closed", quick ? 2 : 3);
  for (const int workers : {1, 2}) {
    const auto small = measure_memory(self, bullet, 50, workers);
    const auto large = measure_memory(self, bullet, 200, workers);
    std::printf("  peak RSS, %d worker%s, Bullet: 50 runs +%ld KiB, 200 runs +%ld KiB over a floor of %ld KiB "
                "(%+ld KiB for 150 more runs; %.0f KiB per worker at 200)\n",
                workers, workers > 1 ? "s" : "", small.second - small.first, large.second - large.first, large.first,
                (large.second - large.first) - (small.second - small.first),
                static_cast<double>(large.second - large.first) / workers);
    std::fflush(stdout);
  }
  if (!skip_mc) {
    std::printf("3. 1,000-run Monte Carlo of paper case 1, 2 workers\n");
    monte_carlo(bullet, "Bullet", quick ? 10 : 1);
    monte_carlo(analytic, "closed", quick ? 10 : 1);
  }
  std::printf("4. boundary search (a search axis)\n");
  search_runs_per_point();
  return 0;
}

}  // namespace
}  // namespace cartpole

int main(int argc, char** argv) {
  try {
    if (argc >= 5 && std::string(argv[1]) == "--memory-child") {
      return cartpole::memory_child(argv[2], std::stoll(argv[3]), std::stoi(argv[4]));
    }
    bool quick = false, skip_mc = false;
    int reps = 5;
    long long runs = 20;
    std::string only;  // overhead, overhead-bullet, overhead-analytic: section 1 only
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--quick") {
        quick = true;
      } else if (a == "--skip-mc") {
        skip_mc = true;
      } else if (a == "--reps" && i + 1 < argc) {
        reps = std::stoi(argv[++i]);
      } else if (a == "--only" && i + 1 < argc) {
      only = argv[++i];
    } else if (a == "--runs" && i + 1 < argc) {
        runs = std::stoll(argv[++i]);
      } else {
        std::fprintf(stderr, "usage: campaign_bench [--quick] [--reps R] [--runs N] [--skip-mc] [--only overhead[-bullet|-analytic]|search]\n");
        return 1;
      }
    }
    if (quick && reps == 5) reps = 3;
    return cartpole::bench(std::filesystem::read_symlink("/proc/self/exe").string(), quick, reps, runs, skip_mc, only);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
