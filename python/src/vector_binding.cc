// cartpole._cartpole.VectorSimulation: n stepped runs in one call, the core of
// cartpole.gym.VectorEnv (python/cartpole/vector_env.py does the Gymnasium API around it).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "python/src/bindings.h"
#include "python/src/vector_simulation.h"

namespace py = pybind11;

namespace cartpole {
namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The step's arrays, new each call (the caller keeps them), and the pointers C++ fills.
struct StepArrays {
  explicit StepArrays(size_t n)
      : observation({n, size_t{4}}),
        true_state({n, size_t{4}}),
        time(n),
        force_requested(n),
        force(n),
        force_applied(n),
        status(n) {}
  VectorStepOutput output() {
    return {observation.mutable_data(), true_state.mutable_data(), time.mutable_data(), force_requested.mutable_data(),
            force.mutable_data(),       force_applied.mutable_data(), status.mutable_data()};
  }
  py::tuple to_tuple() const {
    return py::make_tuple(observation, true_state, time, force_requested, force, force_applied, status);
  }
  py::array_t<double> observation, true_state, time, force_requested, force, force_applied;
  py::array_t<std::int8_t> status;
};

void check_length(const py::array& a, size_t n, const char* what) {
  if (a.ndim() != 1 || static_cast<size_t>(a.shape(0)) != n) {
    throw py::value_error(std::string("VectorSimulation.step: ") + what + " must have shape (" + std::to_string(n) + ",)");
  }
}

}  // namespace

void bind_vector_simulation(py::module_& m) {
  py::list status_names;
  for (const char* name : kStatusNames) status_names.append(name);
  m.attr("vector_status_names") = status_names;

  py::class_<VectorSimulation>(m, "VectorSimulation",
                               R"(VectorSimulation(scenario, n)

n Simulations of one scenario stepped by one call, without the GIL (what cartpole.gym.VectorEnv
drives; use that). Environment i starts with seed scenario.seed + i. reset() and step() return
(observation (n, 4), true_state (n, 4), time, force_requested, force, force_applied, status codes
(int8, names in vector_status_names)).)")
      .def(py::init<const CompiledScenario&, long long>(), py::arg("scenario"), py::arg("n"))
      .def_property_readonly("num_envs", &VectorSimulation::size)
      .def(
          "reset",
          [](VectorSimulation& v, const std::vector<std::uint64_t>& seeds) {
            if (seeds.size() != v.size()) {
              throw py::value_error("VectorSimulation.reset: expected " + std::to_string(v.size()) + " seeds, got " +
                                    std::to_string(seeds.size()));
            }
            StepArrays arrays(v.size());
            const VectorStepOutput out = arrays.output();
            {
              py::gil_scoped_release release;
              v.reset(seeds, out);
            }
            return arrays.to_tuple();
          },
          py::arg("seeds"), "Every environment back to t = 0, environment i with seeds[i].")
      .def(
          "step",
          [](VectorSimulation& v, const Doubles& forces, const py::array_t<std::uint8_t, py::array::forcecast>& reset,
             const py::array_t<std::uint64_t, py::array::forcecast>& seeds, double force_limit) {
            const size_t n = v.size();
            check_length(forces, n, "forces");
            check_length(reset, n, "reset");
            check_length(seeds, n, "seeds");
            StepArrays arrays(n);
            const VectorStepOutput out = arrays.output();
            const double* f = forces.data();
            const std::uint8_t* r = reset.data();
            const std::uint64_t* s = seeds.data();
            {
              py::gil_scoped_release release;
              v.step(f, r, s, force_limit, out);
            }
            return arrays.to_tuple();
          },
          py::arg("forces"), py::arg("reset"), py::arg("seeds"), py::arg("force_limit"),
          "One control period each: environments with reset[i] start a new episode with seeds[i] (their force "
          "ignored), the others hold forces[i] clipped to +-force_limit. Raises cartpole.Error, before any "
          "environment moves, for a non-finite force or an ended environment that is not reset.");
}

}  // namespace cartpole
