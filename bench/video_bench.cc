// Video of the 20 s paper case 2 at 30 fps, 640x480, 4x MSAA, HUD, x264 veryfast CRF 23:
//  - render only (one thread, no encoder) and encode only (no renderer): the per-frame costs
//    t_render and t_encode, wall and CPU time;
//  - end to end in-process (write_run_video, OSMesa -> swscale -> libx264 -> MP4) on 1 render
//    thread and on N (default the machine's cores), and the ratio N / 1;
//  - the bound on `cores` cores: total CPU per frame is t_render + t_encode, so at most
//    cores / (t_render + t_encode) frames/s (printed from wall-time costs, as the target is set,
//    and from CPU-time costs), and the parallel pipeline's fraction of it;
//  - the method of MuJoCo's sample/record.cc in the same run: the same frames, read back as RGB24
//    and piped into `ffmpeg -f rawvideo -pixel_format rgb24 ... -vf vflip -c:v libx264`;
//  - peak memory (VmHWM while making the video, in a child process, on N threads) of a 60 s video
//    vs a 10 s one: frames are streamed, so it should not grow with length.
// Each timing is the best of --repeat runs (default 3; the machine is shared, so wall clocks are
// noisy); the load average is printed before and after.
//
//   build/video/bench/video_bench [--quick] [--threads N] [--repeat R] [SCENARIO]
//   (default scenarios/paper_case2.yaml; --quick: the in-process timings only)
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "src/core/shell_words.h"
#include "render/frame_sampler.h"
#include "render/run_video.h"
#include "render/scene_renderer.h"
#include "render/video_encoder.h"
#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"
#include "render/parallel_frames.h"
#include "src/scenario/scenario.h"

extern char** environ;

namespace cartpole {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double process_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

double thread_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wall and CPU time (the process's, and the calling thread's share) of one piece of work.
struct Timing {
  double wall = 0.0, cpu = 0.0, caller_cpu = 0.0;
};
template <typename Work>
Timing timed(Work&& work) {
  const auto wall = Clock::now();
  const double cpu = process_cpu_seconds();
  const double caller = thread_cpu_seconds();
  work();
  return {seconds_since(wall), process_cpu_seconds() - cpu, thread_cpu_seconds() - caller};
}
Timing best_of(const std::vector<Timing>& runs) {
  return *std::min_element(runs.begin(), runs.end(), [](const Timing& a, const Timing& b) { return a.wall < b.wall; });
}

long vm_hwm_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

ScenarioRun run(const std::string& scenario_path, double duration) {
  std::vector<std::string> overrides;
  if (duration > 0.0) overrides.push_back("duration=" + std::to_string(duration));
  return run_scenario(load_scenario(scenario_path, overrides));
}

std::unique_ptr<SceneRenderer> make_renderer(const ScenarioRun& r, const VideoSettings& settings) {
  OverlayScales scales;
  for (double f : r.result.tape.force_applied) scales.cart_force_reference = std::max(scales.cart_force_reference, std::abs(f));
  scales.disturbance_references.assign(r.disturbance_drawings.size(), 0.0);
  for (size_t row = 0; row < r.result.tape.rows(); ++row)
    for (size_t c = 0; c < r.disturbance_drawings.size(); ++c)
      scales.disturbance_references[c] = std::max(scales.disturbance_references[c], std::abs(r.result.tape.disturbance(row, c)));
  return std::make_unique<SceneRenderer>(r.model, r.disturbance_drawings, scales, settings, r.scenario->name,
                                         r.result.tape.true_state.front().x);
}

// Child mode: make a `duration` s video and print the VmHWM growth while doing it (KiB).
int memory_child(const std::string& scenario_path, double duration, const std::string& out, int threads) {
  ScenarioRun r = run(scenario_path, duration);
  VideoSettings settings = r.scenario->outputs.video;
  settings.width = 640;
  settings.height = 480;
  settings.fps = 30.0;
  const long before = vm_hwm_kib();
  // Reset the high-water mark to the current RSS so the figure is the video's own peak.
  { std::ofstream("/proc/self/clear_refs") << "5"; }
  const long reset = vm_hwm_kib();
  const VideoStatistics stats =
      write_run_video(r.model, r.disturbance_drawings, r.scenario->name, r.result.tape, settings, out, nullptr, threads);
  std::printf("%ld %ld %ld %ld\n", stats.frames, before, reset, vm_hwm_kib());
  return 0;
}

// Child mode: one end-to-end video of the whole run on `threads` render threads; prints wall and
// CPU seconds. In a child because llvmpipe reads LP_NUM_THREADS once, when OSMesa sets up its one
// screen (shared by every context of the process: one pool of rasterizer threads).
int end_to_end_child(const std::string& scenario_path, int threads, const std::string& out) {
  ScenarioRun r = run(scenario_path, 0.0);
  VideoSettings settings = r.scenario->outputs.video;
  settings.format = "mp4";
  settings.width = 640;
  settings.height = 480;
  settings.fps = 30.0;
  settings.crf = 23;
  settings.preset = "veryfast";
  const Timing t = timed([&] {
    write_run_video(r.model, r.disturbance_drawings, r.scenario->name, r.result.tape, settings, out, nullptr, threads);
  });
  std::printf("%.6f %.6f\n", t.wall, t.cpu);
  return 0;
}

// Runs `self` with `arguments` (and LP_NUM_THREADS=`lp`, unset when empty); returns what it printed.
std::string run_child(const std::string& self, const std::vector<std::string>& arguments, const std::string& lp) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<char*> argv = {const_cast<char*>(self.c_str())};
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> environment;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "LP_NUM_THREADS=", 15) != 0) environment.emplace_back(*e);
  }
  if (!lp.empty()) environment.push_back("LP_NUM_THREADS=" + lp);
  std::vector<char*> envp;
  for (std::string& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), envp.data()) != 0) throw Error("spawn failed");
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  std::string output;
  char buffer[256];
  ssize_t got = 0;
  while ((got = ::read(fds[0], buffer, sizeof buffer)) > 0) output.append(buffer, static_cast<size_t>(got));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw Error("a child benchmark failed");
  return output;
}

struct MemoryResult {
  long frames = 0, hwm_before_video = 0, hwm_after = 0;
};

MemoryResult measure_memory(const std::string& self, const std::string& scenario_path, double duration,
                            const std::string& out, int threads) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  const std::string d = std::to_string(duration);
  const std::string t = std::to_string(threads);
  std::vector<char*> argv = {const_cast<char*>(self.c_str()), const_cast<char*>("--memory-child"),
                             const_cast<char*>(scenario_path.c_str()), const_cast<char*>(d.c_str()),
                             const_cast<char*>(out.c_str()), const_cast<char*>(t.c_str()), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ) != 0) throw Error("spawn failed");
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  FILE* in = ::fdopen(fds[0], "r");
  MemoryResult m;
  long reset = 0;
  if (std::fscanf(in, "%ld %ld %ld %ld", &m.frames, &m.hwm_before_video, &reset, &m.hwm_after) != 4) {
    throw Error("the memory child printed no result");
  }
  std::fclose(in);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw Error("the memory child failed");
  m.hwm_before_video = reset;  // the floor the HWM was reset to
  return m;
}

int bench(const std::string& self, const std::string& scenario_path, bool quick, int threads, int repeat) {
  const std::string out_dir = (std::filesystem::temp_directory_path() / ("video_bench_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(out_dir);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::printf("video_bench: %s, 30 fps, 640x480, 4x MSAA, HUD, x264 veryfast crf 23 (%d cores, shared)\n",
              scenario_path.c_str(), cores);
  std::printf("  load average before           %s\n", load_average().c_str());
  const auto t_sim = Clock::now();
  const ScenarioRun r = run(scenario_path, 0.0);
  std::printf("  simulation                    %.2f s of sim in %.2f s (not part of the video timings)\n",
              r.result.t_end, seconds_since(t_sim));
  VideoSettings settings = r.scenario->outputs.video;
  settings.format = "mp4";
  settings.width = 640;
  settings.height = 480;
  settings.fps = 30.0;
  settings.crf = 23;
  settings.preset = "veryfast";
  const long frames = FrameSampler(r.result.tape, settings.fps).frame_count();
  const VideoEncoderOptions encoder_options{settings.width, settings.height, settings.fps, settings.crf, settings.preset};

  // The first 60 frames, for the encode-only runs (and the ffmpeg pipe's).
  std::vector<std::vector<std::uint8_t>> clip;
  {
    const std::unique_ptr<SceneRenderer> renderer = make_renderer(r, settings);
    FrameSampler sampler(r.result.tape, settings.fps);
    for (long k = 0; k < std::min(60L, frames); ++k) {
      renderer->render(sampler.sample(k));
      clip.emplace_back(renderer->rgba(), renderer->rgba() + 640 * 480 * 4);
    }
  }
  std::string gl_renderer;
  auto end_to_end = [&](int render_threads) {
    return timed([&] {
      const VideoStatistics stats = write_run_video(r.model, r.disturbance_drawings, r.scenario->name, r.result.tape,
                                                    settings, out_dir + "/inprocess.mp4", nullptr, render_threads);
      gl_renderer = stats.gl_renderer;
    });
  };
  // Interleaved repetitions, so that a burst of load from elsewhere hits every measure alike.
  std::vector<Timing> render_runs, parallel_render_runs, encode_runs, single_runs, parallel_runs;
  for (int rep = 0; rep < repeat; ++rep) {
    // 1. Render only, one thread, no encoder (the sampler's cost included, as in a video).
    {
      const std::unique_ptr<SceneRenderer> renderer = make_renderer(r, settings);
      FrameSampler sampler(r.result.tape, settings.fps);
      render_runs.push_back(timed([&] {
        for (long k = 0; k < frames; ++k) renderer->render(sampler.sample(k));
      }));
    }
    // 1b. Render only on `threads` threads (each its own context), no encoder: how rendering scales.
    {
      FrameSampler sampler(r.result.tape, settings.fps);
      parallel_render_runs.push_back(timed([&] {
        ParallelFrames parallel_frames(sampler, threads, 640 * 480 * 4, [&] {
          return make_renderer(r, settings);
        });
        for (long k = 0; k < frames; ++k) parallel_frames.next_frame();
      }));
    }
    // 2. Encode only, no renderer: as many frames, cycling through the clip.
    encode_runs.push_back(timed([&] {
      VideoEncoder encoder(out_dir + "/encode_only.mp4", encoder_options);
      for (long k = 0; k < frames; ++k) encoder.write_frame(clip[static_cast<size_t>(k) % clip.size()].data());
      encoder.finish();
    }));
    // 3. End to end on one render thread (the renderer on the caller, the encoder on its worker).
    single_runs.push_back(end_to_end(1));
    // 4. End to end on `threads` render threads.
    parallel_runs.push_back(end_to_end(threads));
  }
  const double n = static_cast<double>(frames);
  const Timing render = best_of(render_runs), encode = best_of(encode_runs);
  const Timing parallel_render = best_of(parallel_render_runs);
  const Timing single = best_of(single_runs), parallel = best_of(parallel_runs);
  const double bound_wall = cores / ((render.wall + encode.wall) / n);
  const double bound_cpu = cores / ((render.cpu + encode.cpu) / n);
  std::printf("  GL renderer                   %s\n", gl_renderer.c_str());
  std::printf("  frames                        %ld (%.3f s of video), best of %d runs each\n", frames, n / 30.0, repeat);
  std::printf("  render (OSMesa, 4x MSAA, HUD) %.0f fps   (%.2f ms/frame wall, %.2f ms CPU, of which %.2f ms on the "
              "calling thread, the rest on llvmpipe's rasterizer threads)\n", n / render.wall,
              1e3 * render.wall / n, 1e3 * render.cpu / n, 1e3 * render.caller_cpu / n);
  std::printf("  render only, %2d threads       %.0f fps   (%.2f ms CPU/frame; %.2fx one thread's fps)\n", threads,
              n / parallel_render.wall, 1e3 * parallel_render.cpu / n, render.wall / parallel_render.wall);
  std::printf("  encode only, in-process       %.0f fps   (%.2f ms/frame wall, %.2f ms CPU)\n", n / encode.wall,
              1e3 * encode.wall / n, 1e3 * encode.cpu / n);
  std::printf("  end to end, in-process        %.2f s = %.0f fps   (1 render thread; %.2f ms CPU/frame)\n", single.wall,
              n / single.wall, 1e3 * single.cpu / n);
  std::printf("  end to end, %2d render threads %.2f s = %.0f fps   (%.2f ms CPU/frame)\n", threads, parallel.wall,
              n / parallel.wall, 1e3 * parallel.cpu / n);
  std::printf("  ratio %d threads / 1 thread    %.2fx end to end (target >= 1.6x)\n", threads, single.wall / parallel.wall);
  // The bound: total CPU per frame is t_render + t_encode (CPU time: llvmpipe rasterizes and x264
  // encodes on several threads each, so a stage's wall time is not its CPU cost).
  std::printf("  cores used by each stage alone render %.2f, encode %.2f (CPU time / wall time)\n", render.cpu / render.wall,
              encode.cpu / encode.wall);
  std::printf("  %d-core bound                  %.0f fps = %d / (t_render + t_encode), CPU costs; %.0f%% of it reached "
              "(target >= 90%%); at most %.2fx today's 1-thread fps\n", cores, bound_cpu, cores,
              100.0 * (n / parallel.wall) / bound_cpu, bound_cpu / (n / single.wall));
  std::printf("  (from wall costs, as if each stage ran on one core: %.0f fps)\n", bound_wall);
  std::printf("  load average after timings    %s\n", load_average().c_str());

  if (quick) {
    std::filesystem::remove_all(out_dir);
    return 0;
  }

  // LP_NUM_THREADS (llvmpipe's rasterizer threads, default the cores), end to end in child
  // processes, the configurations interleaved so that they share the machine's load alike.
  {
    const std::vector<std::string> lp_values = {"", "0", "1"};  // unset: the cores
    const std::vector<int> thread_counts = {1, threads};
    std::vector<std::vector<double>> best(lp_values.size(), std::vector<double>(thread_counts.size(), 1e30));
    for (int rep = 0; rep < repeat; ++rep) {
      for (size_t i = 0; i < lp_values.size(); ++i) {
        for (size_t j = 0; j < thread_counts.size(); ++j) {
          const std::string printed = run_child(
              self, {"--end-to-end-child", scenario_path, std::to_string(thread_counts[j]), out_dir + "/lp.mp4"},
              lp_values[i]);
          best[i][j] = std::min(best[i][j], std::stod(printed));
        }
      }
    }
    std::printf("  end to end by LP_NUM_THREADS (child processes, best of %d):\n", repeat);
    for (size_t i = 0; i < lp_values.size(); ++i) {
      std::printf("    LP_NUM_THREADS=%-8s", lp_values[i].empty() ? "unset" : lp_values[i].c_str());
      for (size_t j = 0; j < thread_counts.size(); ++j) {
        std::printf("  %d render thread%s %4.0f fps", thread_counts[j], thread_counts[j] == 1 ? ": " : "s:", n / best[i][j]);
      }
      std::printf("  (%.2fx today's: unset, 1 thread)\n", best[0][0] / best[i].back());
    }
    std::printf("  load average after LP runs    %s\n", load_average().c_str());
  }

  const std::string ffmpeg = "ffmpeg -y -loglevel error -f rawvideo -pixel_format rgb24 -video_size 640x480 "
                             "-framerate 30 -i - -vf vflip -c:v libx264 -preset veryfast -crf 23 -pix_fmt yuv420p ";
  std::vector<std::uint8_t> rgb(640 * 480 * 3);
  auto to_rgb24 = [&rgb](const std::uint8_t* rgba) {  // what record.cc's glReadPixels(GL_RGB) gives
    for (size_t i = 0, pixels = 640 * 480; i < pixels; ++i) std::memcpy(&rgb[3 * i], &rgba[4 * i], 3);
  };
  auto open_pipe = [&](const std::string& file) {
    FILE* pipe = ::popen((ffmpeg + shell_quoted(out_dir + "/" + file)).c_str(), "w");
    if (pipe == nullptr) throw Error("cannot start ffmpeg");
    return pipe;
  };
  auto write_rgb = [&rgb](FILE* pipe) {
    if (std::fwrite(rgb.data(), 1, rgb.size(), pipe) != rgb.size()) throw Error("ffmpeg pipe closed");
  };

  // 5. The ffmpeg-CLI pipe, end to end: the same frames, read back as RGB24, piped raw.
  const auto t_pipe = Clock::now();
  {
    const std::unique_ptr<SceneRenderer> renderer = make_renderer(r, settings);
    FrameSampler sampler(r.result.tape, settings.fps);
    FILE* pipe = open_pipe("pipe.mp4");
    for (long k = 0; k < sampler.frame_count(); ++k) {
      renderer->render(sampler.sample(k));
      to_rgb24(renderer->rgba());
      write_rgb(pipe);
    }
    if (::pclose(pipe) != 0) throw Error("ffmpeg failed");
  }
  const double pipe_s = seconds_since(t_pipe);

  const auto t_encode_pipe = Clock::now();
  {
    FILE* pipe = open_pipe("encode_only_pipe.mp4");
    for (long k = 0; k < frames; ++k) {
      to_rgb24(clip[static_cast<size_t>(k) % clip.size()].data());
      write_rgb(pipe);
    }
    if (::pclose(pipe) != 0) throw Error("ffmpeg failed");
  }
  const double encode_pipe_s = seconds_since(t_encode_pipe);

  std::printf("  encode only, ffmpeg CLI pipe  %.0f fps   ratio %.2fx\n", n / encode_pipe_s, encode_pipe_s / encode.wall);
  std::printf("  end to end, ffmpeg CLI pipe   %.2f s = %.0f fps\n", pipe_s, n / pipe_s);
  std::printf("  ratio pipe / in-process       %.2fx end to end, 1 render thread (target >= 1.5x)\n", pipe_s / single.wall);

  // 6. Peak memory: a 10 s and a 60 s video on `threads` render threads, each in a fresh child process.
  const MemoryResult ten = measure_memory(self, scenario_path, 10.0, out_dir + "/ten.mp4", threads);
  const MemoryResult sixty = measure_memory(self, scenario_path, 60.0, out_dir + "/sixty.mp4", threads);
  auto show = [threads](const char* label, const MemoryResult& m) {
    // VmHWM after resetting it (clear_refs 5) just before the video; the child's ru_maxrss would
    // include the parent's RSS at spawn time, so it is not used.
    std::printf("  peak RSS, %s  %ld frames, %d render threads: VmHWM %ld KiB from a floor of %ld KiB (+%ld KiB)\n",
                label, m.frames, threads,
                m.hwm_after, m.hwm_before_video, m.hwm_after - m.hwm_before_video);
  };
  show("10 s video", ten);
  show("60 s video", sixty);
  std::printf("  growth 60 s vs 10 s           %+ld KiB for %ld more frames\n",
              (sixty.hwm_after - sixty.hwm_before_video) - (ten.hwm_after - ten.hwm_before_video),
              sixty.frames - ten.frames);
  std::filesystem::remove_all(out_dir);
  return 0;
}

}  // namespace
}  // namespace cartpole

int main(int argc, char** argv) {
  try {
    if (argc >= 5 && std::string(argv[1]) == "--end-to-end-child") {
      return cartpole::end_to_end_child(argv[2], std::stoi(argv[3]), argv[4]);
    }
    if (argc >= 6 && std::string(argv[1]) == "--memory-child") {
      return cartpole::memory_child(argv[2], std::stod(argv[3]), argv[4], std::stoi(argv[5]));
    }
    bool quick = false;  // in-process timings only
    int threads = cartpole::default_video_threads();
    int repeat = 3;
    std::string scenario = std::string(CARTPOLE_SOURCE_DIR) + "/scenarios/paper_case2.yaml";
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--quick") {
        quick = true;
      } else if ((a == "--threads" || a == "--repeat") && i + 1 < argc) {
        const int value = std::stoi(argv[++i]);
        if (value < 1 || value > cartpole::kMaxVideoThreads) throw cartpole::Error(a + ": expected 1-256, got " + argv[i]);
        (a == "--threads" ? threads : repeat) = value;
      } else {
        scenario = a;
      }
    }
    return cartpole::bench(std::filesystem::read_symlink("/proc/self/exe").string(), scenario, quick, threads, repeat);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
