// libFuzzer target: load_model() on arbitrary bytes as a URDF file. A cartpole::Error is a clean
// rejection; any other exception, a crash or a sanitizer report is a finding.
#include "cartpole/core/error.h"
#include "cartpole/model/urdf_loader.h"
#include "tests/fuzz/fuzz_scratch.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path file = cartpole::fuzz::scratch_dir() / "model.urdf";
  cartpole::fuzz::write_file(file, cartpole::fuzz::as_text(data, size));
  try {
    cartpole::load_model(file.string());
  } catch (const cartpole::Error&) {
  }
  return 0;
}
