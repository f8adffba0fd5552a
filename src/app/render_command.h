// `cartpole render RUN_DIR [--out PATH] [--fps F] [--width W] [--height H] [--camera follow|fixed]
// [--format mp4|png] [--package-path DIR ...] ...`: re-renders a finished run's video from its
// telemetry.csv and scenario.yaml (and the model that names), without re-simulating. Settings
// default to the run's outputs.video; flags override them (--package-path adds to its package
// paths). Exit 1 with a message on bad input.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#if CARTPOLE_WITH_RENDER
#include "render/run_video.h"
#endif

namespace cartpole {

struct RenderOverrides {
  std::optional<double> fps;
  std::optional<int> width;
  std::optional<int> height;
  std::optional<std::string> camera;
  std::optional<std::string> format;
  std::optional<double> fov_deg;
  std::optional<double> distance;
  std::optional<int> crf;
  std::optional<std::string> preset;
  std::vector<std::string> package_paths;  // --package-path: searched after the run's own
};

#if CARTPOLE_WITH_RENDER
struct RenderedRun {
  std::string path;
  VideoStatistics statistics;
};

// The work of the command, callable in-process. `out` empty: RUN_DIR/video.mp4 (or RUN_DIR/frames),
// recorded in RUN_DIR/run.json. `threads` 0: default_video_threads().
RenderedRun render_saved_run(const std::string& run_directory, const std::string& out, const RenderOverrides& overrides,
                             int threads = 0);
#endif

// Without render/ (CARTPOLE_WITH_RENDER=OFF) the command takes the same arguments and exits 1.
void add_render_command(CLI::App& app);

}  // namespace cartpole
