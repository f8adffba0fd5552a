// run.json's "video": the video made of a run by `cartpole run --video` or `cartpole render`
// (the run directory's own), with its frame count, render threads and the GL renderer that drew
// it (llvmpipe, softpipe or a GPU driver: frames from different rasterizers may differ). The run
// report shows it; output digests (telemetry.csv, metrics.json) do not cover run.json.
#pragma once

#include <string>

namespace cartpole {

struct RunVideoRecord {
  std::string path;         // as written; recorded relative to the run directory when inside it
  long frames = 0;
  int threads = 1;          // render threads
  std::string gl_renderer;  // glGetString(GL_RENDERER)
};

// Rewrites RUN_DIR/run.json atomically with "video" set (replacing an earlier record); does
// nothing for a run directory without run.json (from an older cartpole). Throws
// cartpole::Error naming run.json when it cannot be read or is not a JSON object.
void record_video_in_run_json(const std::string& run_directory, const RunVideoRecord& video);

}  // namespace cartpole
