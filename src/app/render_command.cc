#include "src/app/render_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "cartpole/core/error.h"
#include "src/core/interrupted.h"
#include "src/core/video_settings.h"
#include "src/io/run_video_record.h"
#include "src/run/saved_run.h"
#include "src/app/argument_checks.h"
#include "src/app/interruption.h"
#include "src/app/optional_modules.h"

namespace cartpole {
namespace {

struct RenderOptions {
  std::string run_directory;
  std::string out;
  RenderOverrides overrides;
  int threads = 0;  // --threads; 0: default_video_threads()
};

template <typename T>
void apply(const std::optional<T>& value, T& field) {
  if (value) field = *value;
}

}  // namespace

#if CARTPOLE_WITH_RENDER
RenderedRun render_saved_run(const std::string& run_directory, const std::string& out,
                             const RenderOverrides& overrides, int threads) {
  require_directories("--package-path", overrides.package_paths);
  if (!out.empty()) {
    require_parent_directory("--out", out);
    require_not_a_run_file("--out", out, run_directory);
  }
  const SavedRun saved = load_saved_run(run_directory);
  VideoSettings settings = saved.scenario.outputs.video;
  apply(overrides.fps, settings.fps);
  apply(overrides.width, settings.width);
  apply(overrides.height, settings.height);
  apply(overrides.camera, settings.camera);
  apply(overrides.format, settings.format);
  apply(overrides.fov_deg, settings.fov_deg);
  apply(overrides.distance, settings.distance);
  apply(overrides.crf, settings.crf);
  apply(overrides.preset, settings.preset);
  settings.package_paths.insert(settings.package_paths.end(), overrides.package_paths.begin(),
                                overrides.package_paths.end());
  try {
    validate_video_settings(settings);  // before the slow part
  } catch (const Error& e) {
    // Its messages name the field ("video.width: ..."); say where the settings came from.
    const bool overridden = overrides.fps || overrides.width || overrides.height || overrides.camera ||
                            overrides.format || overrides.fov_deg || overrides.distance || overrides.crf ||
                            overrides.preset;
    throw Error((std::filesystem::path(run_directory) / "scenario.yaml").string() +
                (overridden ? " with this command's video options: outputs." : ": outputs.") + e.what());
  }

  RenderedRun rendered;
  rendered.path = out.empty() ? default_video_path(run_directory, settings) : out;
  rendered.statistics = write_run_video(saved.model, saved.disturbance_drawings, saved.scenario.name, saved.tape,
                                        settings, rendered.path, &interruption_flag(),
                                        threads > 0 ? threads : default_video_threads());
  // The run directory's own video (the one its report page shows) is recorded in its run.json.
  if (out.empty()) {
    const VideoStatistics& s = rendered.statistics;
    record_video_in_run_json(run_directory, {rendered.path, s.frames, s.threads, s.gl_renderer});
  }
  return rendered;
}
#endif

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand("render", "Re-render a saved run's video (MP4 or PNG frames)");
  render->add_option("run_dir", options->run_directory, "Run directory (from cartpole run --out)")->required();
  render->add_option("--out,-o", options->out, "Output file (mp4) or directory (png); default RUN_DIR/video.mp4")
      ->check(non_empty_path());
  RenderOverrides& o = options->overrides;
  render->add_option("--fps", o.fps, "Frames per second of sim time");
  render->add_option("--width", o.width, "Frame width, pixels (even for mp4)");
  render->add_option("--height", o.height, "Frame height, pixels (even for mp4)");
  render->add_option("--camera", o.camera, "follow (tracks the cart) or fixed");
  render->add_option("--format", o.format, "mp4 (H.264) or png (a frame sequence)");
  render->add_option("--fov", o.fov_deg, "Vertical field of view, degrees");
  render->add_option("--distance", o.distance, "Camera distance to its target, m");
  render->add_option("--crf", o.crf, "x264 constant rate factor, 0-51");
  render->add_option("--preset", o.preset, "x264 preset, e.g. veryfast");
  render->add_option("--package-path", o.package_paths,
                     "Directory holding packages for package://NAME/... meshes, or a package root (repeatable)")
      ->check(non_empty_path());
  render->add_option("--threads", options->threads,
                     "Render threads, each with its own OSMesa context (default 1: llvmpipe already renders on every core)")
      ->check(whole_number_in(1, kMaxVideoThreads));
  render->callback([options] {
#if CARTPOLE_WITH_RENDER
    const RenderedRun rendered =
        render_saved_run(options->run_directory, options->out, options->overrides, options->threads);
    std::cout << "wrote " << rendered.path << " (" << rendered.statistics.frames << " frames in "
              << rendered.statistics.total_seconds << " s, " << rendered.statistics.threads << " render threads, "
              << rendered.statistics.gl_renderer << ")\n";
#else
    throw Error(std::string("render: ") + kBuiltWithoutRender);
#endif
  });
}

}  // namespace cartpole
