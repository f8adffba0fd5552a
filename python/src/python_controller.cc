#include "python/src/python_controller.h"

#include <cmath>

#include "cartpole/controllers/config_field.h"
#include "cartpole/core/registry.h"

namespace py = pybind11;

namespace cartpole {
namespace {

std::string type_name(const py::handle& object) { return py::str(py::type::handle_of(object).attr("__name__")); }

// float(value) for a Python number (float, int, a numpy scalar); refuses bool and anything else,
// saying what came instead.
bool to_number(const py::handle& value, double& number) {
  if (py::isinstance<py::bool_>(value) || py::isinstance<py::str>(value) || !py::hasattr(value, "__float__")) {
    return false;
  }
  number = py::cast<double>(value.attr("__float__")());
  return true;
}

}  // namespace

std::string python_traceback(const py::error_already_set& error) {
  try {
    const py::object format = py::module_::import("traceback").attr("format_exception");
    std::string text;
    // An exception raised by a call from C++ may have no traceback (or type) object: None then.
    auto or_none = [](const py::object& o) { return o ? o : py::none(); };
    for (const py::handle line : format(or_none(error.type()), or_none(error.value()), or_none(error.trace()))) {
      text += py::str(line);
    }
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  } catch (const py::error_already_set&) {
    return error.what();
  }
}

PythonController::PythonController(py::object object, const std::string& where) {
  const py::gil_scoped_acquire gil;
  object_ = std::move(object);
  try {
    inspect(where);
  } catch (...) {
    // The references go while the GIL is held (members are destroyed after it is released).
    object_ = py::object();
    update_ = py::object();
    channels_ = py::object();
    throw;
  }
}

void PythonController::inspect(const std::string& where) {
  label_ = "python controller '" + type_name(object_) + "'";
  for (const char* method : {"reset", "update"}) {
    if (!py::hasattr(object_, method) || !PyCallable_Check(object_.attr(method).ptr())) {
      throw Error(where + ": " + label_ + " has no method " + method +
                  "(); a Python controller needs reset() and update(sensed) -> force, and may have channels()");
    }
  }
  update_ = object_.attr("update");
  channels_ = py::none();
  if (!py::hasattr(object_, "channels")) return;
  channels_ = object_.attr("channels");
  if (!PyCallable_Check(channels_.ptr())) {
    throw Error(where + ": " + label_ + ": channels is not a method; it should return {name: value}");
  }
  py::object channels;
  try {
    channels = channels_();
  } catch (const py::error_already_set& error) {
    throw Error(where + ": " + label_ + ": channels() raised an exception:\n" + python_traceback(error));
  }
  if (!py::isinstance<py::dict>(channels)) {
    throw Error(where + ": " + label_ + ": channels() returned " + type_name(channels) +
                ", expected a dict {name: value} of snake_case names");
  }
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(channels)) {
    const std::string name = py::isinstance<py::str>(key) ? std::string(py::str(key)) : std::string();
    if (!is_snake_case_ascii(name)) {
      throw Error(where + ": " + label_ + ": channels() names a channel " + std::string(py::repr(key)) +
                  "; channel names must be snake_case ASCII strings (a-z, 0-9, _, starting with a letter)");
    }
    channel_names_.push_back(name);
  }
  channel_values_.assign(channel_names_.size(), 0.0);
}

ControllerError PythonController::failure(double t, const std::string& what) const {
  return ControllerError(label_ + " at t = " + format_real(t) + " s: " + what);
}

PythonController::~PythonController() {
  const py::gil_scoped_acquire gil;
  object_ = py::object();
  update_ = py::object();
  channels_ = py::object();
}

void PythonController::reset() {
  const py::gil_scoped_acquire gil;
  reset_failure_.clear();
  try {
    object_.attr("reset")();
  } catch (const py::error_already_set& error) {
    reset_failure_ = "reset() raised an exception:\n" + python_traceback(error);
  }
  channel_values_.assign(channel_names_.size(), 0.0);
}

double PythonController::update(const SensedState& sensed) {
  if (!reset_failure_.empty()) throw failure(sensed.t, reset_failure_);
  const py::gil_scoped_acquire gil;
  py::object result;
  try {
    result = update_(sensed);
  } catch (py::error_already_set& error) {
    // Ctrl-C in the Python process stops the whole run (cartpole.run raises it), not this controller.
    if (error.matches(PyExc_KeyboardInterrupt)) throw;
    throw failure(sensed.t, "update() raised an exception:\n" + python_traceback(error));
  }
  double force = 0.0;
  if (!to_number(result, force)) {
    throw failure(sensed.t, "update() returned " + type_name(result) + " " + std::string(py::repr(result)) +
                                ", expected a number (the cart force in N)");
  }
  // The same fault, and the same `diverged`, as a C++ controller's non-finite force.
  if (!std::isfinite(force)) {
    throw ControllerFault(label_ + " at t = " + format_real(sensed.t) + " s: update() returned a non-finite force F = " +
                          format_real(force) + " N");
  }
  if (!channel_names_.empty()) read_channels(sensed.t);
  return force;
}

void PythonController::read_channels(double t) {
  py::object channels;
  try {
    channels = channels_();
  } catch (const py::error_already_set& error) {
    throw failure(t, "channels() raised an exception:\n" + python_traceback(error));
  }
  if (!py::isinstance<py::dict>(channels) || py::len(channels) != channel_names_.size()) {
    throw failure(t, "channels() returned " + std::string(py::repr(channels)) + "; it named " +
                         std::to_string(channel_names_.size()) + " channels before the run, and must return the same");
  }
  size_t i = 0;
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(channels)) {
    if (!py::isinstance<py::str>(key) || std::string(py::str(key)) != channel_names_[i]) {
      throw failure(t, "channels() returned the key " + std::string(py::repr(key)) + " at position " + std::to_string(i) +
                           " where it named '" + channel_names_[i] + "' before the run");
    }
    if (!to_number(value, channel_values_[i])) {
      throw failure(t, "channels() gave '" + channel_names_[i] + "' the value " + std::string(py::repr(value)) +
                           ", expected a number");
    }
    ++i;
  }
}

}  // namespace cartpole

namespace cartpole {

void bind_sensed_state(py::module_& module) {
  // Registered already (the command's embedded interpreter, then `import cartpole` in a controller's
  // module): the same type under this module's name too.
  if (py::detail::get_type_info(typeid(SensedState)) != nullptr) {
    module.attr("Sensed") = py::type::of<SensedState>();
    return;
  }
  py::class_<SensedState>(module, "Sensed",
                          "What the sensors report at time t, and all a controller sees (noise, delay and quantization "
                          "as the scenario's sensors say). Read-only; SI units and radians.")
      .def_readonly("t", &SensedState::t, "simulation time of the sample [s]")
      .def_readonly("x", &SensedState::x, "cart position along +x [m]")
      .def_readonly("x_dot", &SensedState::x_dot, "cart velocity [m/s]")
      .def_readonly("theta", &SensedState::theta, "pole angle from upright, positive leaning toward +x [rad]")
      .def_readonly("theta_dot", &SensedState::theta_dot, "pole angular velocity [rad/s]")
      .def("__repr__", [](const SensedState& s) {
        return "Sensed(t=" + format_real(s.t) + ", x=" + format_real(s.x) + ", x_dot=" + format_real(s.x_dot) +
               ", theta=" + format_real(s.theta) + ", theta_dot=" + format_real(s.theta_dot) + ")";
      });
}

}  // namespace cartpole
