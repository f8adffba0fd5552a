// Where a URDF <mesh filename="..."> reference points on this machine. Only rendering reads mesh
// files (the plants never do), but where a reference leads is a property of the model and its
// package paths, so it lives here for every reader (renderer, run directories).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cartpole {

// The existing file `reference` names, for a URDF at `urdf_path`:
// - a plain relative path: relative to the URDF's directory; an absolute path: as is;
// - file://PATH (file:///abs/x.stl, file://localhost/abs/x.stl; %XX escapes decoded): PATH, a
//   relative PATH again relative to the URDF's directory;
// - package://NAME/REST: for each DIR of `package_paths` in order, DIR/NAME/REST, or DIR/REST when
//   DIR itself is named NAME (a package root given directly); the first that exists. Relative
//   package paths are relative to the working directory (callers resolve them against their file).
// Throws cartpole::Error naming the URDF, the reference, every candidate path tried and what to
// do, also for a scheme other than package:// and file:// (http://, model://, ...).
std::filesystem::path resolve_mesh_uri(const std::string& reference, const std::string& urdf_path,
                                       const std::vector<std::string>& package_paths);

}  // namespace cartpole
