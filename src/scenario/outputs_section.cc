// The outputs section (telemetry decimation, streaming, video) and package_paths, which only the
// video reads (package:// mesh references).
#include <filesystem>
#include <limits>

#include "src/scenario/scenario_sections.h"

namespace cartpole {
namespace fs = std::filesystem;

// package_paths: directories that hold ROS-style packages, for package:// mesh references (only
// the video reads meshes). A list (or one string), each relative to the scenario file's directory,
// each an existing directory; resolved to absolute paths.
std::vector<std::string> read_package_paths(YamlReader& r, const std::string& scenario_path) {
  const YAML::Node node = r.raw("package_paths");
  std::vector<std::string> paths;
  if (!node.IsDefined() || node.IsNull()) {
    r.set_resolved("package_paths", YAML::Node(YAML::NodeType::Sequence));
    return paths;
  }
  std::vector<YAML::Node> entries;
  if (node.IsScalar()) {
    entries.push_back(node);
  } else if (node.IsSequence()) {
    for (const YAML::Node& entry : node) entries.push_back(entry);
  } else {
    r.fail("package_paths", "expected a directory or a list of directories, got " + describe_yaml(node));
  }
  YAML::Node resolved(YAML::NodeType::Sequence);
  for (const YAML::Node& entry : entries) {
    if (!entry.IsScalar() || entry.Scalar().empty()) {
      r.fail("package_paths", "expected directory names, got " + describe_yaml(entry));
    }
    const fs::path given(entry.Scalar());
    const fs::path directory = given.is_absolute() ? given : fs::path(scenario_path).parent_path() / given;
    std::error_code error;
    if (!fs::is_directory(directory, error)) {
      r.fail("package_paths", "'" + entry.Scalar() + "' is not a directory (looked for " +
                                  directory.lexically_normal().string() + ")");
    }
    paths.push_back(fs::absolute(directory).lexically_normal().string());
    resolved.push_back(paths.back());
  }
  r.set_resolved("package_paths", resolved);
  return paths;
}

OutputSettings read_outputs_section(YamlReader& root) {
  OutputSettings outputs;
  YamlReader o = root.mapping("outputs");
  constexpr long long kMaxInt = std::numeric_limits<int>::max();
  outputs.telemetry_decimation =
      static_cast<int>(o.integer("telemetry_decimation", outputs.telemetry_decimation, 1, kMaxInt));
  outputs.streaming = o.choice("streaming", {"auto", "always", "never"}, outputs.streaming);
  YamlReader v = o.mapping("video");
  VideoSettings& video = outputs.video;
  video.enabled = v.boolean("enabled", video.enabled);
  video.format = v.choice("format", {"mp4", "png"}, video.format);
  video.fps = v.number("fps", video.fps, Domain::positive, "Hz");
  // Bounded here only so that the cast cannot wrap; the renderer checks its own size range.
  video.width = static_cast<int>(v.integer("width", video.width, 1, kMaxInt));
  video.height = static_cast<int>(v.integer("height", video.height, 1, kMaxInt));
  video.camera = v.choice("camera", {"follow", "fixed"}, video.camera);
  video.fov_deg = v.number("fov_deg", video.fov_deg, Domain::positive, "deg");
  video.distance = v.number("distance", video.distance, Domain::positive, "m");
  video.crf = static_cast<int>(v.integer("crf", video.crf, 0, 51));  // x264's range
  video.preset = v.text("preset", video.preset);
  // Checked whether or not this run makes a video: the run directory's scenario.yaml must be
  // one that `cartpole render` takes.
  if (const std::optional<VideoSettingsProblem> problem = find_video_settings_problem(video)) {
    v.fail(problem->field, problem->message);
  }
  v.finish();
  o.finish();
  return outputs;
}

}  // namespace cartpole
