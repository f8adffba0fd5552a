// The pieces of the extension module _cartpole, one per concept; module.cc calls each once.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "cartpole/scenario/compiled_scenario.h"
#include "src/scenario/scenario.h"

namespace cartpole {

void bind_scenario(pybind11::module_& module);    // Scenario (a CompiledScenario), compile()
void bind_run(pybind11::module_& module);         // RunResult, run()
void bind_simulation(pybind11::module_& module);  // Simulation, SimulationSnapshot
void bind_vector_simulation(pybind11::module_& module);  // VectorSimulation (cartpole.gym.VectorEnv)
void bind_frames(pybind11::module_& module);      // FrameRenderer (with render/), has_rendering
void bind_video_writer(pybind11::module_& module);  // VideoWriter (with render/)
void bind_campaign(pybind11::module_& module);    // the core of cartpole.campaign

// A Python value as the YAML text of a --set value (str, bool, int, float, list/tuple, dict).
// Throws pybind11::type_error naming `key` for anything else.
std::string yaml_text_of(const pybind11::handle& value, const std::string& key);

}  // namespace cartpole
