// cartpole.Simulation: a scenario stepped from Python, one control period per step(force).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <vector>

#include "python/src/bindings.h"
#include "python/src/stepwise_simulation.h"

namespace py = pybind11;

namespace cartpole {
namespace {

py::dict joint_state_dict(const JointState& s) {
  py::dict d;
  d["x"] = s.x;
  d["x_dot"] = s.x_dot;
  d["theta"] = s.theta;
  d["theta_dot"] = s.theta_dot;
  return d;
}

py::array_t<double> sensed_array(const SensedState& s) {
  py::array_t<double> a(4);
  double* p = a.mutable_data();
  p[0] = s.x;
  p[1] = s.x_dot;
  p[2] = s.theta;
  p[3] = s.theta_dot;
  return a;
}

// CartPoleEnv's info dict (python/cartpole/gym.py documents the keys), built once per step: its
// keys made once (a str from a C string per key and step cost as much as the step's physics).
py::dict env_info(const StepwiseSimulation& s, double requested, double force) {
  static const auto* keys = new std::vector<py::str>{"time", "status", "message", "true_state", "force_requested",
                                                      "force_clipped", "force_applied", "x", "x_dot", "theta",
                                                      "theta_dot"};
  const std::vector<py::str>& k = *keys;
  const JointState& q = s.true_state();
  py::dict true_state;
  true_state[k[7]] = q.x;
  true_state[k[8]] = q.x_dot;
  true_state[k[9]] = q.theta;
  true_state[k[10]] = q.theta_dot;
  py::dict info;
  info[k[0]] = s.time();
  info[k[1]] = s.status();
  info[k[2]] = s.message();
  info[k[3]] = true_state;
  info[k[4]] = requested;
  info[k[5]] = force != requested;
  info[k[6]] = s.applied_force();
  return info;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<StepwiseSimulation::Snapshot>(m, "SimulationSnapshot",
                                           "Everything that changes during a run, at one control instant "
                                           "(Simulation.snapshot()); Simulation.restore() continues from it exactly.")
      .def_property_readonly("time", [](const StepwiseSimulation::Snapshot& s) { return s.time; }, "s")
      .def_property_readonly("status", [](const StepwiseSimulation::Snapshot& s) { return s.status; },
                             "'running' or how the run had ended");

  py::class_<StepwiseSimulation>(m, "Simulation",
                                 R"(Simulation(scenario, seed=None)

A compiled scenario stepped from Python: step(force) holds the force for one control period
(the scenario's controller.rate_hz) and stops at the next control instant, where `sensed` is
what a controller would be given. The run is the simulator's own (the same plant, sensors,
actuator, disturbances and end conditions as cartpole.run), its loop kept live and paused at each
control instant, so snapshot()/restore() are exact. seed: the sensors' noise seed (default: the scenario's).)")
      .def(py::init([](const CompiledScenario& compiled, std::optional<std::uint64_t> seed) {
             return std::make_unique<StepwiseSimulation>(compiled, seed.value_or(compiled->seed));
           }),
           py::arg("scenario"), py::arg("seed") = py::none())
      .def("reset", &StepwiseSimulation::reset, py::arg("seed") = py::none(),
           "Back to the scenario's initial state at t = 0, the sensors re-seeded (with `seed` when given).")
      .def("step", &StepwiseSimulation::step, py::arg("force"),
           "Holds `force` [N] (the actuator then limits it) for one control period. Raises cartpole.Error for a "
           "non-finite force or after the run ended (status != 'running').")
      .def_property_readonly("sensed", &StepwiseSimulation::sensed,
                             "cartpole.Sensed at `time`: the sensors' output (noise, delay, quantization), all a "
                             "controller may see. After the run ended, the last reading.")
      .def_property_readonly("observation", [](const StepwiseSimulation& s) { return sensed_array(s.sensed()); },
                             "`sensed` as a float64 array [x, x_dot, theta, theta_dot]")
      .def_property_readonly("true_state", [](const StepwiseSimulation& s) { return joint_state_dict(s.true_state()); },
                             "the plant's state at `time` (x, x_dot, theta, theta_dot): for analysis, not for control")
      .def_property_readonly("time", &StepwiseSimulation::time, "s")
      .def_property_readonly("status", &StepwiseSimulation::status,
                             "'running', or how the run ended: 'completed' (the scenario's duration), 'fell', "
                             "'track_limit', 'diverged'")
      .def_property_readonly("message", &StepwiseSimulation::message, "why the run ended ('' while running)")
      .def_property_readonly("applied_force", &StepwiseSimulation::applied_force,
                             "N: what the actuator applied over the last physics step (after its limits)")
      .def_property_readonly("seed", &StepwiseSimulation::seed, "the sensors' noise seed of this episode")
      .def(
          "_env_step",
          [](StepwiseSimulation& s, double requested, double limit) {
            const double force = std::clamp(requested, -limit, limit);
            s.step(force);
            return py::make_tuple(sensed_array(s.sensed()), s.status(), env_info(s, requested, force), force);
          },
          py::arg("requested"), py::arg("limit"),
          "CartPoleEnv.step's core in one call: step(clip(requested, -limit, limit)), then (observation, status, "
          "info, force).")
      .def(
          "_env_info", [](const StepwiseSimulation& s, double requested, double force) { return env_info(s, requested, force); },
          py::arg("requested"), py::arg("force"), "CartPoleEnv's info dict now.")
      .def("snapshot", &StepwiseSimulation::snapshot, "The whole state now, for restore().")
      .def("restore", &StepwiseSimulation::restore, py::arg("snapshot"),
           "Continues from a snapshot of this scenario's simulation: every later step is bit-identical to the "
           "steps that followed snapshot().");
}

}  // namespace cartpole
