// Copies a run's model into its run directory (src/io/run_model_files.h describes what is
// carried and how it is recorded), so the directory no longer depends on where the model was.
#pragma once

#include <string>

#include "src/io/run_model_files.h"
#include "cartpole/model/model_description.h"

namespace cartpole {

// The folder of RUN_DIR the model is copied into.
inline constexpr const char* kRunModelFolder = "model";

// How scenario.yaml's header says that the caller's controller object ran, not the scenario's
// (write_run_outputs writes it, load_saved_run looks for it).
inline constexpr const char* kObjectControllerNote = "# The controller was an object of type '";

// Copies model.source_path to RUN_DIR/model/<its file name>, and every mesh file a visual names by
// a relative path to the same place relative to that copy (RUN_DIR/model/meshes/x.stl for
// "meshes/x.stl"), so the copied URDF, unchanged, finds them. Meshes named by a URI (package://,
// file://) or an absolute path, missing, or placed outside RUN_DIR's subfolders by "..", are not
// copied: they are listed with the reason. Throws cartpole::Error when a file cannot be copied.
RunModelFiles copy_model_into_run_directory(const ModelDescription& model, const std::string& run_directory);

}  // namespace cartpole
