#include "python/src/embedded_interpreter.h"

#include <pybind11/embed.h>

#include <mutex>

#include "python/src/python_controller.h"
#include "python/src/python_controller_type.h"

namespace py = pybind11;

namespace cartpole {
namespace {

void start_embedded_interpreter() {
  static std::once_flag once;
  std::call_once(once, [] {
    // No Python signal handlers: the command handles SIGINT and SIGTERM itself (interruption.h).
    py::initialize_interpreter(false);
    {
      // cartpole.Sensed, the type update() receives, in a module of its own.
      py::module_ module = py::reinterpret_borrow<py::module_>(py::module_::import("types").attr("ModuleType")("_cartpole_embedded"));
      bind_sensed_state(module);
      py::module_::import("sys").attr("modules")["_cartpole_embedded"] = module;
    }
    // Released: each Python call takes the GIL (campaign workers are threads).
    PyEval_SaveThread();
  });
}

}  // namespace

void register_embedded_python_controllers() {
  controller_registry().add(python_controller_type(start_embedded_interpreter));
}

}  // namespace cartpole
