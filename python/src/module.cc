// The extension module cartpole._cartpole; python/cartpole/__init__.py re-exports it as `cartpole`.
#include <pybind11/pybind11.h>

#include "cartpole/core/error.h"
#include "python/src/bindings.h"
#include "python/src/python_controller.h"
#include "python/src/python_controller_type.h"

namespace py = pybind11;

PYBIND11_MODULE(_cartpole, m) {
  m.doc() = "cartpole's engine, sensors, controllers and metrics from Python (docs/python.md)";
  // Bad input (a scenario field, a run directory): the message names the file, the field, what was
  // expected and what was found.
  py::register_exception<cartpole::Error>(m, "Error", PyExc_ValueError);
  m.attr("Error").attr("__doc__") =
      "Bad input: the message names the file, the field, what was expected and what was found.";
  cartpole::bind_sensed_state(m);
  cartpole::bind_scenario(m);
  cartpole::bind_run(m);
  cartpole::bind_simulation(m);
  cartpole::bind_vector_simulation(m);
  cartpole::bind_frames(m);
  cartpole::bind_video_writer(m);
  cartpole::bind_campaign(m);
  // Scenarios compiled from Python may name a Python controller class too (no interpreter to start).
  if (cartpole::controller_registry().find("python") == nullptr) {
    cartpole::controller_registry().add(cartpole::python_controller_type({}));
  }
}
