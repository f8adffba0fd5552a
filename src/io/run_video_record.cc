#include "src/io/run_video_record.h"

#include <filesystem>

#include "cartpole/core/error.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/io/run_report.h"

namespace cartpole {
namespace fs = std::filesystem;

void record_video_in_run_json(const std::string& run_directory, const RunVideoRecord& video) {
  const std::string path = (fs::path(run_directory) / "run.json").string();
  if (!fs::exists(path)) return;  // a run directory from before run.json: nothing to add to
  nlohmann::ordered_json run = read_json_file(path, "the run.json of a run directory");
  if (!run.is_object()) throw Error(path + ": expected a JSON object (a run's provenance), got " + run.type_name());
  const fs::path directory = fs::absolute(run_directory).lexically_normal();
  const fs::path file = fs::absolute(video.path).lexically_normal();
  const fs::path relative = file.lexically_relative(directory);
  const bool inside = !relative.empty() && *relative.begin() != "..";
  run["video"] = {{"file", inside ? relative.generic_string() : file.generic_string()},
                  {"frames", video.frames},
                  {"render_threads", video.threads},
                  {"gl_renderer", video.gl_renderer}};
  write_file_atomically(path, json_text(run));
}

}  // namespace cartpole
