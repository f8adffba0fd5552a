#include "cartpole/render/run_video.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "cartpole/render/frame_sampler.h"
#include "cartpole/render/png_sequence_writer.h"
#include "cartpole/render/scene_renderer.h"
#include "cartpole/render/video_encoder.h"
#include "cartpole/core/error.h"
#include "cartpole/core/interrupted.h"
#include "cartpole/core/text.h"

namespace cartpole {
namespace {

constexpr int min_size = 16;
constexpr int max_size = 8192;
constexpr double max_fps = 240.0;

const std::vector<std::string>& x264_presets() {
  static const std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                   "medium",    "slow",      "slower",   "veryslow", "placebo"};
  return presets;
}


}  // namespace

void validate_video_settings(const VideoSettings& s) {
  auto size_check = [](const char* field, int value) {
    if (value < min_size || value > max_size) {
      throw Error(std::string("video.") + field + ": expected " + std::to_string(min_size) + "-" +
                  std::to_string(max_size) + " pixels, got " + std::to_string(value));
    }
  };
  size_check("width", s.width);
  size_check("height", s.height);
  if (s.format != "mp4" && s.format != "png") {
    throw Error("video.format: expected mp4 or png, got '" + s.format + "'");
  }
  if (s.format == "mp4" && (s.width % 2 != 0 || s.height % 2 != 0)) {
    throw Error("video.width/height: H.264 yuv420p needs even sizes, got " + std::to_string(s.width) + "x" +
                std::to_string(s.height) + " (odd sizes are refused, not padded; format png takes any size)");
  }
  if (!(s.fps > 0.0) || s.fps > max_fps) {
    throw Error("video.fps: expected more than 0 and at most " + std::to_string(static_cast<int>(max_fps)) +
                " frames per second, got " + std::to_string(s.fps));
  }
  if (s.camera != "follow" && s.camera != "fixed") {
    throw Error("video.camera: expected follow or fixed, got '" + s.camera + "'");
  }
  if (!(s.fov_deg > 0.0 && s.fov_deg < 170.0)) {
    throw Error("video.fov_deg: expected a vertical field of view in (0, 170) degrees, got " + std::to_string(s.fov_deg));
  }
  if (!(s.distance > 0.0 && std::isfinite(s.distance))) {
    throw Error("video.distance: expected a positive distance in m, got " + std::to_string(s.distance));
  }
  if (s.crf < 0 || s.crf > 51) throw Error("video.crf: expected 0-51, got " + std::to_string(s.crf));
  const auto& presets = x264_presets();
  if (std::find(presets.begin(), presets.end(), s.preset) == presets.end()) {
    throw Error("video.preset: expected one of " + join(presets) + ", got '" + s.preset + "'");
  }
}

std::string default_video_path(const std::string& run_directory, const VideoSettings& settings) {
  return run_directory + (settings.format == "png" ? "/frames" : "/video.mp4");
}

VideoStatistics write_run_video(const ModelDescription& model, std::vector<DisturbanceDrawing> disturbances,
                                const std::string& title, const Tape& tape, const VideoSettings& settings,
                                const std::string& output_path, const std::atomic<bool>* interrupt) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  validate_video_settings(settings);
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
  SceneRenderer renderer(model, std::move(disturbances), scales, settings, title, tape.true_state.front().x);

  VideoStatistics statistics;
  std::chrono::duration<double> rendering{0.0};
  for (long k = 0; k < sampler.frame_count(); ++k) {
    if (interrupt != nullptr && interrupt->load(std::memory_order_relaxed)) {
      // The sink's destructor removes its temporary file: nothing is left at output_path.
      throw Interrupted(output_path + ": interrupted at frame " + std::to_string(k) + " of " +
                        std::to_string(sampler.frame_count()) + ": the video was not written");
    }
    const FrameState state = sampler.sample(k);
    const auto before = Clock::now();
    renderer.render(state);
    rendering += Clock::now() - before;
    sink->write_frame(renderer.rgba());
  }
  sink->finish();
  statistics.frames = sampler.frame_count();
  statistics.render_seconds = rendering.count();
  statistics.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return statistics;
}

}  // namespace cartpole
