// libFuzzer target: read_telemetry_csv() on arbitrary bytes as a telemetry.csv. A
// cartpole::Error is a clean rejection; anything else is a finding.
#include "cartpole/core/error.h"
#include "src/io/telemetry_csv.h"
#include "tests/fuzz/fuzz_scratch.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path file = cartpole::fuzz::scratch_dir() / "telemetry.csv";
  cartpole::fuzz::write_file(file, cartpole::fuzz::as_text(data, size));
  try {
    cartpole::read_telemetry_csv(file.string());
  } catch (const cartpole::Error&) {
  }
  return 0;
}
