// Soak: long runs with sensor noise, a disturbance and telemetry, and their peak memory. Each run
// is a child `cartpole run` process (the real command, outputs included); its peak resident set
// comes from wait4's ru_maxrss. Printed against the baseline measured in the same invocation: a
// 1-minute run of the same scenario.
//   1 min, in memory (the default below 512 MiB of tape)     the baseline
//   1 min, streamed (outputs.streaming: always)
//   1 h,   streamed (auto: its tape would take ~1 GiB)         must be flat against 1 min streamed
//   24 h,  streamed, telemetry every 100th row (--full only: ~86 M steps, tens of minutes)
// Usage: soak_bench [--full] [--keep DIR]
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace {

struct ChildRun {
  int exit_code = -1;
  long peak_kib = 0;
  double seconds = 0.0;
};

ChildRun run_child(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  ChildRun result;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "soak_bench: cannot start %s: %s\n", argv[0], std::strerror(errno));
    return result;
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) < 0) return result;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.peak_kib = usage.ru_maxrss;  // KiB on Linux
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  bool full = false;
  std::string keep;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--full") {
      full = true;
    } else if (a == "--keep" && i + 1 < argc) {
      keep = argv[++i];
    } else {
      std::fprintf(stderr, "usage: soak_bench [--full] [--keep DIR]\n");
      return 1;
    }
  }
  const std::string cartpole = CARTPOLE_BINARY;
  const std::string scenario = std::string(CARTPOLE_SOURCE_DIR) + "/scenarios/lab.yaml";
  const std::filesystem::path base =
      keep.empty() ? std::filesystem::temp_directory_path() / ("cartpole_soak_" + std::to_string(::getpid()))
                   : std::filesystem::path(keep);
  std::filesystem::create_directories(base);

  struct Case {
    const char* label;
    double duration;
    const char* streaming;
    int decimation;
  };
  std::vector<Case> cases = {{"1 min, in memory", 60, "never", 1},
                             {"1 min, streamed ", 60, "always", 1},
                             {"1 h,   streamed ", 3600, "auto", 1}};
  if (full) cases.push_back({"24 h,  streamed ", 86400, "auto", 100});

  std::printf("soak: scenarios/lab.yaml (encoder noise and quantization, 2 ms delay, phi on 5-10 s), "
              "Bullet RK4 at 1 ms, full telemetry\n");
  long baseline = 0, streamed_minute = 0;
  int failures = 0;
  for (const Case& c : cases) {
    const std::filesystem::path out = base / (std::to_string(static_cast<long>(c.duration)) + "_" + c.streaming);
    const ChildRun r = run_child({cartpole, "run", scenario, "--out", out.string(), "--quiet", "--set",
                                  "duration=" + std::to_string(c.duration), "--set",
                                  std::string("outputs.streaming=") + c.streaming, "--set",
                                  "outputs.telemetry_decimation=" + std::to_string(c.decimation)});
    std::error_code error;
    const auto csv_bytes = std::filesystem::file_size(out / "telemetry.csv", error);
    if (r.exit_code != 0) ++failures;
    if (baseline == 0) baseline = r.peak_kib;
    if (std::string(c.streaming) == "always") streamed_minute = r.peak_kib;
    std::printf("  %s  %8.0f s simulated in %7.1f s: exit %d, peak RSS %8ld KiB = %5.2fx the 1 min in memory",
                c.label, c.duration, r.seconds, r.exit_code, r.peak_kib,
                baseline > 0 ? static_cast<double>(r.peak_kib) / static_cast<double>(baseline) : 0.0);
    if (streamed_minute > 0 && std::string(c.streaming) != "never") {
      std::printf(", %5.2fx the 1 min streamed", static_cast<double>(r.peak_kib) / static_cast<double>(streamed_minute));
    }
    std::printf("; telemetry.csv %.1f MiB\n", error ? 0.0 : static_cast<double>(csv_bytes) / (1024.0 * 1024.0));
  }
  if (keep.empty()) std::filesystem::remove_all(base);
  return failures == 0 ? 0 : 1;
}
