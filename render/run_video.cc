#include "render/run_video.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "render/frame_sampler.h"
#include "render/png_sequence_writer.h"
#include "render/scene_renderer.h"
#include "render/video_encoder.h"
#include "cartpole/core/error.h"
#include "src/core/interrupted.h"
#include "cartpole/core/name_lists.h"
#include "render/parallel_frames.h"

namespace cartpole {

void validate_video_settings(const VideoSettings& s) {
  if (const std::optional<VideoSettingsProblem> problem = find_video_settings_problem(s)) {
    throw Error("video." + problem->field + ": " + problem->message);
  }
}

std::string default_video_path(const std::string& run_directory, const VideoSettings& settings) {
  return run_directory + (settings.format == "png" ? "/frames" : "/video.mp4");
}

// One: OSMesa's llvmpipe already rasterizes on every core from a single context (one gallium
// screen per process, its thread pool shared by all contexts), so more render threads overlapped
// only the calling thread's 0.3-0.6 ms of a 5-8 ms frame and measured 0.72-1.25x the one-thread
// speed at 12-18 % more CPU on 2 cores (bench/video_bench --threads 2). --threads is for renderers
// that do not parallelize themselves (softpipe, some GPU drivers).
int default_video_threads() { return 1; }

VideoStatistics write_run_video(const ModelDescription& model, std::vector<DisturbanceDrawing> disturbances,
                                const std::string& title, const Tape& tape, const VideoSettings& settings,
                                const std::string& output_path, const std::atomic<bool>* interrupt, int threads) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  validate_video_settings(settings);
  if (threads < 1 || threads > kMaxVideoThreads) {
    throw Error(title + ": video render threads: expected 1-" + std::to_string(kMaxVideoThreads) + ", got " +
                std::to_string(threads));
  }
  if (tape.disturbance_columns.size() != disturbances.size()) {
    throw Error(title + ": the scenario lists " + std::to_string(disturbances.size()) +
                " disturbances but the telemetry has " + std::to_string(tape.disturbance_columns.size()) +
                " disturbance columns");
  }
  FrameSampler sampler(tape, settings.fps);

  OverlayScales scales;
  scales.cart_force_reference = 0.0;
  for (double f : tape.force_applied) scales.cart_force_reference = std::max(scales.cart_force_reference, std::abs(f));
  scales.disturbance_references.assign(disturbances.size(), 0.0);
  for (size_t r = 0; r < tape.rows(); ++r) {
    for (size_t c = 0; c < disturbances.size(); ++c) {
      scales.disturbance_references[c] = std::max(scales.disturbance_references[c], std::abs(tape.disturbance(r, c)));
    }
  }

  std::unique_ptr<FrameSink> sink;
  if (settings.format == "png") {
    sink = std::make_unique<PngSequenceWriter>(output_path, settings.width, settings.height);
  } else {
    VideoEncoderOptions options;
    options.width = settings.width;
    options.height = settings.height;
    options.fps = settings.fps;
    options.crf = settings.crf;
    options.preset = settings.preset;
    sink = std::make_unique<VideoEncoder>(output_path, options);
  }
  const double fixed_camera_x = tape.true_state.front().x;
  auto interrupted_at = [&](long k) {
    // The sink's destructor removes its temporary file: nothing is left at output_path.
    return Interrupted(output_path + ": interrupted at frame " + std::to_string(k) + " of " +
                       std::to_string(sampler.frame_count()) + ": the video was not written");
  };
  VideoStatistics statistics;
  statistics.threads = static_cast<int>(std::min<long>(threads, sampler.frame_count()));
  if (statistics.threads == 1) {
    SceneRenderer renderer(model, std::move(disturbances), scales, settings, title, fixed_camera_x);
    statistics.gl_renderer = renderer.gl_renderer();
    std::chrono::duration<double> rendering{0.0};
    for (long k = 0; k < sampler.frame_count(); ++k) {
      if (interrupt != nullptr && interrupt->load(std::memory_order_relaxed)) throw interrupted_at(k);
      const FrameState state = sampler.sample(k);
      const auto before = Clock::now();
      renderer.render(state);
      rendering += Clock::now() - before;
      sink->write_frame(renderer.rgba());
    }
    statistics.render_seconds = rendering.count();
  } else {
    // Each worker builds its own renderer (and OSMesa context) on its own thread.
    const ParallelFrames::MakeRenderer make_renderer = [&] {
      return std::make_unique<SceneRenderer>(model, disturbances, scales, settings, title, fixed_camera_x);
    };
    const size_t frame_bytes = static_cast<size_t>(settings.width) * static_cast<size_t>(settings.height) * 4;
    ParallelFrames frames(sampler, statistics.threads, frame_bytes, make_renderer);
    for (long k = 0; k < sampler.frame_count(); ++k) {
      if (interrupt != nullptr && interrupt->load(std::memory_order_relaxed)) throw interrupted_at(k);
      sink->write_frame(frames.next_frame());
    }
    statistics.gl_renderer = frames.gl_renderer();
    statistics.render_seconds = frames.render_seconds();
  }
  sink->finish();
  statistics.frames = sampler.frame_count();
  statistics.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return statistics;
}

}  // namespace cartpole
