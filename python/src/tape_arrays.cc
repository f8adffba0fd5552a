#include "python/src/tape_arrays.h"

#include <pybind11/numpy.h>

#include <cstddef>
#include <type_traits>

namespace py = pybind11;

namespace cartpole {
namespace {

// The column's name without its " [unit]".
std::string without_unit(const std::string& column) { return column.substr(0, column.find(" [")); }

}  // namespace

py::dict tape_arrays(const Tape& tape, const std::shared_ptr<const void>& owner) {
  // One capsule holds the owner; every array names it as its base.
  auto* held = new std::shared_ptr<const void>(owner);
  const py::capsule base(held, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
  const auto rows = static_cast<py::ssize_t>(tape.rows());
  py::dict columns;
  auto add = [&](const std::string& name, const auto* first, size_t stride_bytes) {
    using Value = std::remove_cv_t<std::remove_pointer_t<decltype(first)>>;
    py::array_t<Value> array({rows}, {static_cast<py::ssize_t>(stride_bytes)}, first, base);
    py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    columns[py::str(name)] = std::move(array);
  };
  // A null pointer for an empty tape is fine: the arrays then have no rows.
  add("t", tape.t.data(), sizeof(double));
  const JointState* state = tape.true_state.data();
  add("x", &state->x, sizeof(JointState));
  add("x_dot", &state->x_dot, sizeof(JointState));
  add("theta", &state->theta, sizeof(JointState));
  add("theta_dot", &state->theta_dot, sizeof(JointState));
  const SensedState* sensed = tape.sensed.data();
  add("sensed_x", &sensed->x, sizeof(SensedState));
  add("sensed_x_dot", &sensed->x_dot, sizeof(SensedState));
  add("sensed_theta", &sensed->theta, sizeof(SensedState));
  add("sensed_theta_dot", &sensed->theta_dot, sizeof(SensedState));
  add("force_command", tape.force_command.data(), sizeof(double));
  add("force_applied", tape.force_applied.data(), sizeof(double));
  add("actuator_limiting", tape.actuator_limiting.data(), sizeof(unsigned char));
  const JointLoads* loads = tape.joint_loads.data();
  add("cart_damping", &loads->cart_damping, sizeof(JointLoads));
  add("cart_friction", &loads->cart_friction, sizeof(JointLoads));
  add("cart_stuck", &loads->cart_stuck, sizeof(JointLoads));
  add("pole_damping", &loads->pole_damping, sizeof(JointLoads));
  add("pole_friction", &loads->pole_friction, sizeof(JointLoads));
  add("pole_stuck", &loads->pole_stuck, sizeof(JointLoads));
  // Row-major blocks: column j starts j values in and strides a whole row.
  const size_t disturbances = tape.disturbance_columns.size();
  for (size_t j = 0; j < disturbances; ++j) {
    add(without_unit(tape.disturbance_columns[j]), rows == 0 ? nullptr : tape.disturbance_values.data() + j, disturbances * sizeof(double));
  }
  const size_t channels = tape.controller_channels.size();
  for (size_t j = 0; j < channels; ++j) {
    add("ctrl_" + tape.controller_channels[j], rows == 0 ? nullptr : tape.controller_values.data() + j, channels * sizeof(double));
  }
  return columns;
}

}  // namespace cartpole
