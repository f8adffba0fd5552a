#include "src/core/video_settings.h"

#include <algorithm>
#include <cmath>

#include "src/core/number_format.h"
#include "cartpole/core/name_lists.h"

namespace cartpole {
namespace {

constexpr int kMinSize = 16;
constexpr int kMaxSize = 8192;
// Frames per second of sim time: below 1 the encoder's time base is no longer a frame rate players
// take (and 1e-300 rounds to 0/1); above 240 a frame is shorter than any display shows.
constexpr double kMinFps = 1.0;
constexpr double kMaxFps = 240.0;

const std::vector<std::string>& x264_presets() {
  static const std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                   "medium",    "slow",      "slower",   "veryslow", "placebo"};
  return presets;
}

}  // namespace

std::optional<VideoSettingsProblem> find_video_settings_problem(const VideoSettings& s) {
  for (const auto& [field, value] : {std::pair<const char*, int>{"width", s.width}, {"height", s.height}}) {
    if (value < kMinSize || value > kMaxSize) {
      return VideoSettingsProblem{field, "expected " + std::to_string(kMinSize) + "-" + std::to_string(kMaxSize) +
                                             " pixels, got " + std::to_string(value)};
    }
  }
  if (s.format != "mp4" && s.format != "png") {
    return VideoSettingsProblem{"format", "expected mp4 or png, got '" + s.format + "'"};
  }
  if (s.format == "mp4" && (s.width % 2 != 0 || s.height % 2 != 0)) {
    return VideoSettingsProblem{s.width % 2 != 0 ? "width" : "height",
                                "H.264 yuv420p needs even sizes, got " + std::to_string(s.width) + "x" +
                                    std::to_string(s.height) +
                                    " (odd sizes are refused, not padded; format png takes any size)"};
  }
  if (!(s.fps >= kMinFps && s.fps <= kMaxFps)) {
    return VideoSettingsProblem{"fps", "expected 1 to 240 frames per second of sim time, got " + format_double(s.fps)};
  }
  if (s.camera != "follow" && s.camera != "fixed") {
    return VideoSettingsProblem{"camera", "expected follow or fixed, got '" + s.camera + "'"};
  }
  if (!(s.fov_deg > 0.0 && s.fov_deg < 170.0)) {
    return VideoSettingsProblem{"fov_deg", "expected a vertical field of view in (0, 170) degrees, got " +
                                               format_double(s.fov_deg)};
  }
  if (!(s.distance > 0.0 && std::isfinite(s.distance))) {
    return VideoSettingsProblem{"distance", "expected a positive distance in m, got " + format_double(s.distance)};
  }
  if (s.crf < 0 || s.crf > 51) return VideoSettingsProblem{"crf", "expected 0-51, got " + std::to_string(s.crf)};
  const auto& presets = x264_presets();
  if (std::find(presets.begin(), presets.end(), s.preset) == presets.end()) {
    return VideoSettingsProblem{"preset", "expected one of " + join(presets) + ", got '" + s.preset + "'"};
  }
  return std::nullopt;
}

}  // namespace cartpole
