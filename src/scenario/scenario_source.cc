#include "src/scenario/scenario_source.h"

#include "src/config/yaml_reader.h"
#include "src/core/input_file.h"

namespace cartpole {

ScenarioSource::ScenarioSource(std::string file) : file_(std::move(file)) {
  contents_ = read_input_file(file_, "scenario file");
  parse_yaml_mapping(contents_, file_, "scenario");  // every check, once
}

YAML::Node ScenarioSource::document() const {
  // Parsed from memory: YAML::Clone would drop the line marks every message cites. The text
  // passed every check of parse_yaml_mapping() when it was read.
  return YAML::Load(contents_);
}

ModelDescription ScenarioSource::model(const std::string& path, const ModelLoadOptions& joints) const {
  const std::string key = path + '\n' + joints.cart_joint_name + '\n' + joints.pole_joint_name;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const auto found = models_.find(key); found != models_.end()) return *found->second;
  }
  // Loaded outside the lock (a URDF with meshes takes a while); two threads may both load it once.
  auto loaded = std::make_shared<const ModelDescription>(load_model(path, joints));
  const std::lock_guard<std::mutex> lock(mutex_);
  model_paths_.insert(path);
  return *models_.emplace(key, std::move(loaded)).first->second;
}

bool ScenarioSource::has_read_model(const std::string& path) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return model_paths_.count(path) != 0;
}

}  // namespace cartpole
