// Controller type python: a scenario names a Python class,
//   controller: {type: python, module: my_controllers, class: SwingFree, kp: 40}
// and every run makes a fresh SwingFree(kp=40.0) (a PythonController). The module is imported
// from the scenario file's directory first, then sys.path. Registered by the extension module (a
// scenario compiled from Python) and by the `cartpole` command (its embedded interpreter).
#pragma once

#include <functional>

#include "cartpole/controllers/controller_registry.h"

namespace cartpole {

// `start_interpreter` runs before the first import (the embedded interpreter); empty inside a
// Python process. Each Python call takes the GIL, so runs on several threads take turns.
ControllerType python_controller_type(std::function<void()> start_interpreter);

}  // namespace cartpole
