#include <filesystem>

#include "src/scenario/scenario.h"

namespace cartpole {

std::vector<std::string> scenario_input_files(const Scenario& scenario) {
  std::vector<std::string> files;
  if (!scenario.file.empty()) files.push_back(std::filesystem::absolute(scenario.file).lexically_normal().string());
  if (!scenario.model_path.empty()) files.push_back(scenario.model_path);
  if (!scenario.nominal.urdf.empty()) files.push_back(scenario.nominal.urdf);
  if (scenario.controller) {
    for (const std::string& file : scenario.controller->input_files()) files.push_back(file);
  }
  return files;
}

}  // namespace cartpole
