// libFuzzer target: load_campaign() on arbitrary campaign YAML. The campaign file is written
// beside base.yaml (a short LQR scenario, tests/data/campaigns/short_lqr_scenario.yaml) and three
// directories below a copy of models/, so the corpus's `base: base.yaml` resolves. Loading a
// campaign loads the base scenario a few times per axis (and once per listed value that is not a
// number, at most 1000); nothing is simulated. A cartpole::Error is a clean rejection; anything
// else is a finding.
#include <string>

#include "cartpole/campaign/campaign_file.h"
#include "cartpole/core/error.h"
#include "tests/fuzz/fuzz_scratch.h"

namespace {

namespace fs = std::filesystem;

const fs::path& campaign_file() {
  static const fs::path file = [] {
    const fs::path top = cartpole::fuzz::scratch_dir() / "campaign";
    const fs::path dir = top / "a" / "b" / "c";
    fs::create_directories(dir);
    fs::create_directories(top / "models");
    for (const auto& entry : fs::directory_iterator(fs::path(CARTPOLE_SOURCE_DIR) / "models")) {
      fs::copy_file(entry.path(), top / "models" / entry.path().filename(), fs::copy_options::overwrite_existing);
    }
    fs::copy_file(fs::path(CARTPOLE_SOURCE_DIR) / "tests/data/campaigns/short_lqr_scenario.yaml", dir / "base.yaml",
                  fs::copy_options::overwrite_existing);
    return dir / "campaign.yaml";
  }();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(cartpole::fuzz::as_text(data, size));
  // As in scenario_loader_fuzz: a plugin controller would dlopen() whatever library it names.
  if (input.find("plugin") != std::string::npos) return 0;
  cartpole::fuzz::write_file(campaign_file(), input);
  try {
    cartpole::load_campaign(campaign_file().string());
  } catch (const cartpole::Error&) {
  }
  return 0;
}
