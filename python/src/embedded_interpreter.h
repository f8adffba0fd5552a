// The Python interpreter inside the `cartpole` command, for controller type python: started the
// first time a scenario names one (commands that never load such a scenario never start it), and
// never finalized (controllers and recipes may outlive main's scope in static objects).
#pragma once

namespace cartpole {

// Adds controller type python to controller_registry(), with this interpreter as its starter.
void register_embedded_python_controllers();

}  // namespace cartpole
