// What a run's tape costs: bytes per physics step, and the counts its messages print.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "cartpole/core/tape.h"
#include "src/scenario/scenario_sections.h"

namespace cartpole {

size_t tape_bytes_per_step(size_t disturbance_columns, size_t controller_channels) {
  return sizeof(double) + sizeof(JointState) + sizeof(SensedState) + 2 * sizeof(double) + sizeof(unsigned char) +
         sizeof(JointLoads) +
         sizeof(double) * (disturbance_columns + controller_channels);
}

// A count in full below 1e15, where every digit means something, in scientific notation above
// (a 1e-300 s step is 1e+301 steps, not three hundred digits).
std::string count_text(double value, int decimals) {
  std::ostringstream out;
  if (std::abs(value) < 1e15) {
    out << std::fixed << std::setprecision(decimals) << value;
  } else {
    out << std::setprecision(4) << value;
  }
  return out.str();
}

}  // namespace cartpole
