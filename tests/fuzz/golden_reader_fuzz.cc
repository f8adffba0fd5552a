// libFuzzer target: load_golden() on arbitrary bytes as a golden file. A cartpole::Error is a
// clean rejection; anything else is a finding.
#include "src/check/golden.h"
#include "cartpole/core/error.h"
#include "tests/fuzz/fuzz_scratch.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path file = cartpole::fuzz::scratch_dir() / "golden.json";
  cartpole::fuzz::write_file(file, cartpole::fuzz::as_text(data, size));
  try {
    const cartpole::Golden golden = cartpole::load_golden(file.string());
    // What `check` prints for every entry: must not fail on anything load_golden accepted.
    for (const cartpole::GoldenMetric& metric : golden.metrics) {
      (void)metric.allowed_deviation();
      (void)metric.tolerance_text();
    }
  } catch (const cartpole::Error&) {
  }
  return 0;
}
