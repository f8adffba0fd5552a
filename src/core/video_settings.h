#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cartpole {

// Video of a run (render/): frames sampled in sim time at `fps`, encoded in-process.
struct VideoSettings {
  bool enabled = false;          // also turned on by `cartpole run --video`
  std::string format = "mp4";    // mp4 (H.264, yuv420p) | png (a numbered frame sequence)
  double fps = 30.0;
  int width = 640;               // pixels
  int height = 480;
  std::string camera = "follow"; // follow (tracks the cart) | fixed
  double fov_deg = 45.0;         // vertical field of view
  double distance = 3.0;         // m from the camera to its target
  int crf = 23;                  // x264 constant rate factor (0-51)
  std::string preset = "veryfast";  // x264 preset
  // Directories searched for package://NAME/... mesh references (src/model/mesh_uri.h), in
  // order: each a package's parent directory, or a package root itself. From the scenario's
  // top-level package_paths and `--package-path`; only rendering reads meshes.
  std::vector<std::string> package_paths;
};

// Render threads of one video (`--threads`), each with its own OSMesa context: 1 to this.
constexpr int kMaxVideoThreads = 256;

// What the renderer and the encoder can make: checked when a scenario is loaded (so that a run
// directory's scenario.yaml is never one that `render` refuses) and again before rendering.
struct VideoSettingsProblem {
  std::string field;    // under outputs.video: "width", "fps", ...
  std::string message;  // what was expected and what was found
};
std::optional<VideoSettingsProblem> find_video_settings_problem(const VideoSettings& settings);

}  // namespace cartpole
