#include "src/io/run_model_files.h"

#include "src/io/json_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "cartpole/core/error.h"
#include "src/io/atomic_file.h"
#include "src/io/file_digest.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

nlohmann::ordered_json copied_file_json(const CopiedFile& copied) {
  return {{"file", copied.file}, {"sha256", copied.sha256}};
}


// A recorded file must lie inside the run directory: relative, and never stepping out with "..".
bool inside_run_directory(const std::string& file) {
  const fs::path path(file);
  if (path.empty() || path.is_absolute()) return false;
  for (const fs::path& part : path) {
    if (part == "..") return false;
  }
  return true;
}

CopiedFile recorded_file(const Json& entry, const std::string& key, const std::string& run_json_path) {
  const auto text = [&](const char* field) -> std::string {
    if (!entry.is_object() || !entry.contains(field) || !entry.at(field).is_string()) {
      throw Error(run_json_path + ": " + key + "." + field + ": expected a string (got " +
                  (entry.is_object() && entry.contains(field) ? entry.at(field).dump() : std::string("nothing")) + ")");
    }
    return entry.at(field).get<std::string>();
  };
  CopiedFile copied{text("file"), text("sha256")};
  if (!inside_run_directory(copied.file)) {
    throw Error(run_json_path + ": " + key + ".file: expected a path inside the run directory (got '" +
                copied.file + "')");
  }
  return copied;
}

void verify_file(const CopiedFile& recorded, const fs::path& run_directory, const std::string& run_json_path) {
  const std::string path = (run_directory / recorded.file).string();
  if (!fs::is_regular_file(path)) {
    throw Error(path + ": missing from the run directory (" + run_json_path + " records it with SHA-256 " +
                recorded.sha256 + ")");
  }
  const std::string actual = sha256_hex_of_file(path);
  if (actual != recorded.sha256) {
    throw Error(path + ": SHA-256 differs from the one recorded in " + run_json_path + " (recorded " +
                recorded.sha256 + ", actual " + actual + "): the file was changed after the run");
  }
}

}  // namespace

CopiedFile copy_into_run_directory(const std::string& source, const std::string& run_directory,
                                   const std::string& file) {
  const fs::path target = fs::path(run_directory) / file;
  std::error_code error;
  fs::create_directories(target.parent_path(), error);
  if (error) throw Error(target.parent_path().string() + ": cannot create the directory: " + error.message());
  const std::string bytes = read_file_bytes(source);
  write_file_atomically(target.string(), bytes);
  return CopiedFile{fs::path(file).generic_string(), sha256_hex(bytes)};
}

void record_run_model_files(const RunModelFiles& files, nlohmann::ordered_json& run_json) {
  run_json["model"] = copied_file_json(files.model);
  nlohmann::ordered_json meshes = nlohmann::ordered_json::array();
  for (const CopiedFile& mesh : files.meshes) meshes.push_back(copied_file_json(mesh));
  run_json["meshes"] = meshes;
  if (files.meshes_not_copied.empty()) return;
  nlohmann::ordered_json not_copied = nlohmann::ordered_json::array();
  for (const MeshNotCopied& mesh : files.meshes_not_copied) {
    not_copied.push_back({{"reference", mesh.reference}, {"reason", mesh.reason}});
  }
  run_json["meshes_not_copied"] = not_copied;
}

void verify_run_model_files(const std::string& run_directory) {
  const fs::path dir(run_directory);
  const std::string run_json_path = (dir / "run.json").string();
  if (!fs::exists(run_json_path)) return;
  const Json run = read_json_file(run_json_path, "the run.json of a run directory");
  if (!run.is_object() || !run.contains("model")) return;
  verify_file(recorded_file(run.at("model"), "model", run_json_path), dir, run_json_path);
  if (!run.contains("meshes")) return;
  const Json& meshes = run.at("meshes");
  if (!meshes.is_array()) throw Error(run_json_path + ": meshes: expected a list (got " + meshes.dump() + ")");
  for (size_t i = 0; i < meshes.size(); ++i) {
    verify_file(recorded_file(meshes[i], "meshes[" + std::to_string(i) + "]", run_json_path), dir, run_json_path);
  }
}

}  // namespace cartpole
