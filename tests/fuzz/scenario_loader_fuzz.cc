// libFuzzer target: load_scenario() with --set overrides. The input is a scenario YAML, then
// optionally a line "%%" followed by one override ("key.path=value") per line, as `cartpole run
// --set` passes them. The YAML is written three directories below a copy of models/, and those
// models are also one directory up, so both "../models/x.urdf" (scenarios/) and
// "../../../models/x.urdf" (tests/data/scenarios/) resolve. A cartpole::Error is a clean
// rejection; anything else is a finding.
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "src/scenario/scenario.h"
#include "tests/fuzz/fuzz_scratch.h"

namespace {

namespace fs = std::filesystem;

const fs::path& scenario_file() {
  static const fs::path file = [] {
    const fs::path top = cartpole::fuzz::scratch_dir();
    const fs::path scenario_dir = top / "a" / "b" / "c";
    fs::create_directories(scenario_dir);
    for (const fs::path& models : {top / "models", top / "a" / "b" / "models"}) {
      fs::create_directories(models);
      for (const auto& entry : fs::directory_iterator(fs::path(CARTPOLE_SOURCE_DIR) / "models")) {
        fs::copy_file(entry.path(), models / entry.path().filename(), fs::copy_options::overwrite_existing);
      }
    }
    return scenario_dir / "scenario.yaml";
  }();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(cartpole::fuzz::as_text(data, size));
  // A plugin controller dlopen()s the library the scenario names: loading arbitrary shared
  // objects by design, not input parsing, so those inputs are skipped.
  if (input.find("plugin") != std::string::npos) return 0;

  std::string yaml = input;
  std::vector<std::string> overrides;
  const size_t separator = input.find("\n%%\n");
  if (separator != std::string::npos) {
    yaml = input.substr(0, separator + 1);
    size_t start = separator + 4;
    while (start <= input.size()) {
      size_t end = input.find('\n', start);
      if (end == std::string::npos) end = input.size();
      if (end > start || end < input.size()) overrides.push_back(input.substr(start, end - start));
      start = end + 1;
    }
  }
  cartpole::fuzz::write_file(scenario_file(), yaml);
  try {
    cartpole::load_scenario(scenario_file().string(), overrides);
  } catch (const cartpole::Error&) {
  }
  return 0;
}
