// Video of the 20 s paper case 2 at 30 fps, 640x480: render fps, encode fps and end-to-end time of
// the in-process pipeline (OSMesa -> swscale -> libx264 -> MP4) against the method of MuJoCo's
// sample/record.cc measured in the same run: the same frames, read back as RGB24 and piped into
// `ffmpeg -f rawvideo -pixel_format rgb24 ... -vf vflip -c:v libx264` (same preset and CRF).
// Then peak memory (VmHWM while making the video, in a child process) of a 60 s video vs a 10 s
// one: frames are streamed, so it should not grow with length.
//
//   build/video/bench/video_bench [--quick] [SCENARIO]   (default scenarios/paper_case2.yaml;
//   --quick: the in-process timings only)
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cartpole/core/shell_words.h"
#include "cartpole/render/frame_sampler.h"
#include "cartpole/render/run_video.h"
#include "cartpole/render/scene_renderer.h"
#include "cartpole/render/video_encoder.h"
#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"

extern char** environ;

namespace cartpole {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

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

SceneRenderer make_renderer(const ScenarioRun& r, const VideoSettings& settings) {
  OverlayScales scales;
  for (double f : r.result.tape.force_applied) scales.cart_force_reference = std::max(scales.cart_force_reference, std::abs(f));
  scales.disturbance_references.assign(r.disturbance_drawings.size(), 0.0);
  for (size_t row = 0; row < r.result.tape.rows(); ++row)
    for (size_t c = 0; c < r.disturbance_drawings.size(); ++c)
      scales.disturbance_references[c] = std::max(scales.disturbance_references[c], std::abs(r.result.tape.disturbance(row, c)));
  return SceneRenderer(r.model, r.disturbance_drawings, scales, settings, r.scenario.name, r.result.tape.true_state.front().x);
}

// Child mode: make a `duration` s video and print the VmHWM growth while doing it (KiB).
int memory_child(const std::string& scenario_path, double duration, const std::string& out) {
  ScenarioRun r = run(scenario_path, duration);
  VideoSettings settings = r.scenario.outputs.video;
  settings.width = 640;
  settings.height = 480;
  settings.fps = 30.0;
  const long before = vm_hwm_kib();
  // Reset the high-water mark to the current RSS so the figure is the video's own peak.
  { std::ofstream("/proc/self/clear_refs") << "5"; }
  const long reset = vm_hwm_kib();
  const VideoStatistics stats = write_run_video(r.model, r.disturbance_drawings, r.scenario.name, r.result.tape, settings, out);
  std::printf("%ld %ld %ld %ld\n", stats.frames, before, reset, vm_hwm_kib());
  return 0;
}

struct MemoryResult {
  long frames = 0, hwm_before_video = 0, hwm_after = 0;
};

MemoryResult measure_memory(const std::string& self, const std::string& scenario_path, double duration,
                            const std::string& out) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  const std::string d = std::to_string(duration);
  std::vector<char*> argv = {const_cast<char*>(self.c_str()), const_cast<char*>("--memory-child"),
                             const_cast<char*>(scenario_path.c_str()), const_cast<char*>(d.c_str()),
                             const_cast<char*>(out.c_str()), nullptr};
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

int bench(const std::string& self, const std::string& scenario_path, bool render_only) {
  const std::string out_dir = (std::filesystem::temp_directory_path() / ("video_bench_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(out_dir);
  std::printf("video_bench: %s, 30 fps, 640x480, x264 veryfast crf 23 (2-core machine, shared)\n", scenario_path.c_str());
  const auto t_sim = Clock::now();
  const ScenarioRun r = run(scenario_path, 0.0);
  std::printf("  simulation                    %.2f s of sim in %.2f s (not part of the video timings)\n",
              r.result.t_end, seconds_since(t_sim));
  VideoSettings settings = r.scenario.outputs.video;
  settings.width = 640;
  settings.height = 480;
  settings.fps = 30.0;
  settings.crf = 23;
  settings.preset = "veryfast";

  // 1. In-process, end to end: render, then hand the frame to the encoder (which converts and
  //    encodes on its worker thread while the next frame renders).
  double render_s = 0.0;
  long frames = 0;
  std::vector<std::vector<std::uint8_t>> clip;  // the first 60 frames, for the encode-only runs
  const auto t_ours = Clock::now();
  {
    SceneRenderer renderer = make_renderer(r, settings);
    FrameSampler sampler(r.result.tape, settings.fps);
    VideoEncoderOptions options{settings.width, settings.height, settings.fps, settings.crf, settings.preset};
    VideoEncoder encoder(out_dir + "/inprocess.mp4", options);
    for (long k = 0; k < sampler.frame_count(); ++k) {
      const FrameState state = sampler.sample(k);
      const auto a = Clock::now();
      renderer.render(state);
      render_s += seconds_since(a);
      encoder.write_frame(renderer.rgba());
      if (clip.size() < 60) clip.emplace_back(renderer.rgba(), renderer.rgba() + 640 * 480 * 4);
    }
    encoder.finish();
    frames = sampler.frame_count();
  }
  const double ours_s = seconds_since(t_ours);
  if (render_only) {
    std::printf("  render %.0f fps, end to end %.0f fps\n", static_cast<double>(frames) / render_s,
                static_cast<double>(frames) / ours_s);
    return 0;
  }

  const std::string ffmpeg = "ffmpeg -y -loglevel error -f rawvideo -pixel_format rgb24 -video_size 640x480 "
                             "-framerate 30 -i - -vf vflip -c:v libx264 -preset veryfast -crf 23 -pix_fmt yuv420p ";
  std::vector<std::uint8_t> rgb(640 * 480 * 3);
  auto to_rgb24 = [&rgb](const std::uint8_t* rgba) {  // what record.cc's glReadPixels(GL_RGB) gives
    for (size_t i = 0, n = 640 * 480; i < n; ++i) std::memcpy(&rgb[3 * i], &rgba[4 * i], 3);
  };
  auto open_pipe = [&](const std::string& file) {
    FILE* pipe = ::popen((ffmpeg + shell_quoted(out_dir + "/" + file)).c_str(), "w");
    if (pipe == nullptr) throw Error("cannot start ffmpeg");
    return pipe;
  };
  auto write_rgb = [&rgb](FILE* pipe) {
    if (std::fwrite(rgb.data(), 1, rgb.size(), pipe) != rgb.size()) throw Error("ffmpeg pipe closed");
  };

  // 2. The ffmpeg-CLI pipe, end to end: the same frames, read back as RGB24, piped raw.
  const auto t_pipe = Clock::now();
  {
    SceneRenderer renderer = make_renderer(r, settings);
    FrameSampler sampler(r.result.tape, settings.fps);
    FILE* pipe = open_pipe("pipe.mp4");
    for (long k = 0; k < sampler.frame_count(); ++k) {
      renderer.render(sampler.sample(k));
      to_rgb24(renderer.rgba());
      write_rgb(pipe);
    }
    if (::pclose(pipe) != 0) throw Error("ffmpeg failed");
  }
  const double pipe_s = seconds_since(t_pipe);

  // 3. Encode only (no rendering): 600 frames cycling through the first 60 rendered ones.
  const auto t_encode = Clock::now();
  {
    VideoEncoderOptions options{settings.width, settings.height, settings.fps, settings.crf, settings.preset};
    VideoEncoder encoder(out_dir + "/encode_only.mp4", options);
    for (long k = 0; k < frames; ++k) encoder.write_frame(clip[static_cast<size_t>(k) % clip.size()].data());
    encoder.finish();
  }
  const double encode_s = seconds_since(t_encode);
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

  const double n = static_cast<double>(frames);
  std::printf("  frames                        %ld (%.3f s of video)\n", frames, n / 30.0);
  std::printf("  render (OSMesa, 4x MSAA, HUD) %.0f fps\n", n / render_s);
  std::printf("  encode only, in-process       %.0f fps\n", n / encode_s);
  std::printf("  encode only, ffmpeg CLI pipe  %.0f fps   ratio %.2fx\n", n / encode_pipe_s, encode_pipe_s / encode_s);
  std::printf("  end to end, in-process        %.2f s = %.0f fps\n", ours_s, n / ours_s);
  std::printf("  end to end, ffmpeg CLI pipe   %.2f s = %.0f fps\n", pipe_s, n / pipe_s);
  std::printf("  ratio pipe / in-process       %.2fx end to end (target >= 1.5x)\n", pipe_s / ours_s);

  // 4. Peak memory: a 10 s and a 60 s video, each in a fresh child process.
  const MemoryResult ten = measure_memory(self, scenario_path, 10.0, out_dir + "/ten.mp4");
  const MemoryResult sixty = measure_memory(self, scenario_path, 60.0, out_dir + "/sixty.mp4");
  auto show = [](const char* label, const MemoryResult& m) {
    // VmHWM after resetting it (clear_refs 5) just before the video; the child's ru_maxrss would
    // include the parent's RSS at spawn time, so it is not used.
    std::printf("  peak RSS, %s  %ld frames: VmHWM %ld KiB from a floor of %ld KiB (+%ld KiB)\n", label, m.frames,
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
    if (argc >= 5 && std::string(argv[1]) == "--memory-child") {
      return cartpole::memory_child(argv[2], std::stod(argv[3]), argv[4]);
    }
    std::vector<std::string> args(argv + 1, argv + argc);
    const bool quick = !args.empty() && args.front() == "--quick";  // in-process timings only
    if (quick) args.erase(args.begin());
    const std::string scenario = !args.empty() ? args.front() : std::string(CARTPOLE_SOURCE_DIR) + "/scenarios/paper_case2.yaml";
    return cartpole::bench(std::filesystem::read_symlink("/proc/self/exe").string(), scenario, quick);
  } catch (const cartpole::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
