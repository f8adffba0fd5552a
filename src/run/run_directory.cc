#include "src/run/run_directory.h"

#include <filesystem>
#include <iterator>
#include <optional>
#include <set>

namespace cartpole {
namespace {

namespace fs = std::filesystem;

struct MeshPlacement {
  fs::path source;       // where the mesh is now
  std::string file;      // where it goes, relative to the run directory
};

// Where a mesh reference is copied from and to, or why it is not copied.
std::optional<MeshPlacement> place_mesh(const std::string& reference, const fs::path& urdf_directory,
                                        std::string& reason) {
  if (reference.find("://") != std::string::npos) {
    reason = "a URI (" + reference.substr(0, reference.find("://") + 3) +
             "): only paths relative to the URDF are copied; the copied URDF still names the URI";
    return std::nullopt;
  }
  const fs::path relative(reference);
  if (relative.is_absolute()) {
    reason = "an absolute path: only paths relative to the URDF are copied; the copied URDF still names it";
    return std::nullopt;
  }
  const fs::path file = (fs::path(kRunModelFolder) / relative).lexically_normal();
  // "../meshes/x.stl" from model/ lands in RUN_DIR/meshes/: still carried. Beyond that it would
  // leave the run directory, or sit beside the run's own outputs (scenario.yaml, run.json, ...).
  const bool outside = file.empty() || *file.begin() == "..";
  if (outside || std::distance(file.begin(), file.end()) < 2) {
    reason = "its path relative to the URDF places the copy " +
             std::string(outside ? "outside the run directory" : "beside the run's own outputs");
    return std::nullopt;
  }
  const fs::path source = (urdf_directory / relative).lexically_normal();
  if (!fs::is_regular_file(source)) {
    reason = "not found at " + source.string();
    return std::nullopt;
  }
  return MeshPlacement{source, file.generic_string()};
}

}  // namespace

RunModelFiles copy_model_into_run_directory(const ModelDescription& model, const std::string& run_directory) {
  const fs::path urdf(model.source_path);
  RunModelFiles files;
  files.model = copy_into_run_directory(
      urdf.string(), run_directory, (fs::path(kRunModelFolder) / urdf.filename()).generic_string());

  // A mesh several visuals share (under one spelling or another) is copied, or listed, once.
  std::set<std::string> seen_references, copied_files;
  for (const Link& link : model.links) {
    for (const Visual& visual : link.visuals) {
      if (visual.geometry.type != Geometry::Type::mesh) continue;
      const std::string& reference = visual.geometry.mesh_filename;
      if (!seen_references.insert(reference).second) continue;
      std::string reason;
      if (const std::optional<MeshPlacement> placement = place_mesh(reference, urdf.parent_path(), reason)) {
        if (!copied_files.insert(placement->file).second) continue;
        files.meshes.push_back(copy_into_run_directory(placement->source.string(), run_directory, placement->file));
      } else {
        files.meshes_not_copied.push_back({reference, "link '" + link.name + "': " + reason});
      }
    }
  }
  return files;
}

}  // namespace cartpole
