// A scenario file as read from disk, once: its text, checked, and the models it names, loaded.
// Every compile of the file (the scenario itself, a campaign's runs, a margin search's probes)
// starts from a fresh parse of that text in memory and takes its models from here, so no run
// reads a file again or loads a URDF again. Safe to use from several threads. Private to src/scenario/.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "cartpole/model/model_description.h"
#include "cartpole/model/urdf_loader.h"

namespace cartpole {

class ScenarioSource {
 public:
  // Reads and parses `file` (a YAML mapping; cartpole::Error naming the file otherwise).
  explicit ScenarioSource(std::string file);

  const std::string& file() const { return file_; }
  // The parsed file, a tree of its own for the --set overrides to edit.
  YAML::Node document() const;
  // The model at `path` (absolute) with `joints`, loaded on the first request and copied after.
  // A model that fails to load is not kept: each request reports the same error.
  ModelDescription model(const std::string& path, const ModelLoadOptions& joints) const;
  // Whether a model at `path` (absolute) was loaded (with any joints).
  bool has_read_model(const std::string& path) const;

 private:
  std::string file_;
  std::string contents_;  // the file's bytes, read once
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::shared_ptr<const ModelDescription>> models_;
  mutable std::set<std::string> model_paths_;  // of models_
};

}  // namespace cartpole
