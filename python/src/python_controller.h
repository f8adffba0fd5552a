// A Controller whose reset/update are a Python object's methods (docs/python.md): any object with
// reset() and update(sensed) -> force, and optionally channels() -> {name: value} for ctrl_*
// telemetry. The simulator sees it as any C++ controller: the sensed state only, at the control
// rate. Failures of the Python code end the run with status `error` (ControllerError: the
// controller's name, the time, the traceback); a non-finite force is a ControllerFault, the same
// `diverged` as for a C++ controller.
//
// Every method takes the GIL (cheap when the calling thread holds it already, as the extension's
// run() does), so the command's campaign workers, which are threads, take turns in Python.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "cartpole/controllers/controller.h"

namespace cartpole {

class PythonController final : public Controller {
 public:
  // Throws cartpole::Error (prefixed by `where`, e.g. "scenario.yaml: controller.class") when the
  // object lacks a callable reset or update, or channels() does not name snake_case channels.
  PythonController(pybind11::object object, const std::string& where);
  ~PythonController() override;
  PythonController(const PythonController&) = delete;
  PythonController& operator=(const PythonController&) = delete;

  std::string type() const override { return "python"; }
  void reset() override;
  double update(const SensedState& sensed) override;
  const std::vector<std::string>& channel_names() const override { return channel_names_; }
  std::vector<double> channel_values() const override { return channel_values_; }

  // "python controller 'PdInPython'": the object's class, as messages name it.
  const std::string& label() const { return label_; }

 private:
  // Finds reset/update/channels and the channel names (the constructor, with the GIL).
  void inspect(const std::string& where);
  // The channels' values from channels(), checked against the names it gave first.
  void read_channels(double t);
  ControllerError failure(double t, const std::string& what) const;

  pybind11::object object_;
  pybind11::object update_;
  pybind11::object channels_;  // None without channels()
  std::string label_;
  std::string reset_failure_;  // reset() raised: the next update ends the run with it
  std::vector<std::string> channel_names_;
  std::vector<double> channel_values_;
};

// "Traceback (most recent call last): ..." of the Python exception in flight (error_already_set).
std::string python_traceback(const pybind11::error_already_set& error);

}  // namespace cartpole

namespace cartpole {
// Registers cartpole.Sensed (the SensedState update() receives) in `module`: the extension and the
// embedded interpreter's module both call it, once.
void bind_sensed_state(pybind11::module_& module);
}  // namespace cartpole
