// The model files a run directory carries, so that it can be moved or copied to another machine
// and still be rendered, plotted and re-run: write_run_outputs copies the URDF into RUN_DIR/model/
// (and the mesh files its visuals reference, each at the same place relative to the copy, so the
// copy's references resolve unchanged) and records every copy's SHA-256 in run.json:
//   "model":  {"file": "model/cartpole.urdf", "sha256": "<64 hex digits>"}
//   "meshes": [{"file": "model/meshes/cart.stl", "sha256": "..."}, ...]
//   "meshes_not_copied": [{"reference": "package://cart/cart.stl", "reason": "..."}]  (when any)
// Whatever reads a run directory's model checks the copies against those digests first, so a
// changed copy is reported instead of silently drawing another model.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cartpole {

struct CopiedFile {
  std::string file;    // relative to the run directory, '/'-separated: "model/cartpole.urdf"
  std::string sha256;  // of the bytes copied (src/io/file_digest.h)
};

// A mesh reference the run directory does not carry, and why (a package:// URI, an absolute path,
// a missing file): run.json says so rather than claiming the directory is complete.
struct MeshNotCopied {
  std::string reference;  // as written in the URDF
  std::string reason;
};

struct RunModelFiles {
  CopiedFile model;
  std::vector<CopiedFile> meshes;
  std::vector<MeshNotCopied> meshes_not_copied;
};

// Copies `source` to RUN_DIR/`file` (directories created, written atomically) and digests the
// bytes copied. Throws cartpole::Error naming the file that cannot be read or written.
CopiedFile copy_into_run_directory(const std::string& source, const std::string& run_directory,
                                   const std::string& file);

// Adds the "model", "meshes" and (when any) "meshes_not_copied" entries to a run.json document.
void record_run_model_files(const RunModelFiles& files, nlohmann::ordered_json& run_json);

// Checks every file RUN_DIR/run.json records against its SHA-256. Throws cartpole::Error naming
// the file, the recorded and the actual digest when they differ, or the file when it is missing.
// A run directory without run.json, or whose run.json records no model (written before run
// directories carried their model, and naming it by an absolute path), passes unchecked.
void verify_run_model_files(const std::string& run_directory);

}  // namespace cartpole
