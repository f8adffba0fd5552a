// cartpole.FrameRenderer: frames of a Simulation as H x W x 3 uint8 arrays, drawn by the OSMesa
// renderer of the videos (render/scene_renderer.h) at the scenario's outputs.video settings; what
// cartpole.gym.CartPoleEnv(render_mode="rgb_array").render() returns.
#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "python/src/bindings.h"
#include "python/src/stepwise_simulation.h"
#if CARTPOLE_WITH_RENDER
#include "render/run_video.h"
#include "render/scene_renderer.h"
#endif

namespace py = pybind11;

namespace cartpole {

#if CARTPOLE_WITH_RENDER
namespace {

// Arrow lengths relative to the largest value each channel can take in this scenario: the
// actuator's limit (10 N without one) and each disturbance's largest magnitude over the run,
// sampled on 2000 instants (its schedules are functions of time alone).
OverlayScales overlay_scales(const Scenario& scenario, const Disturbances& disturbances) {
  OverlayScales scales;
  scales.cart_force_reference = std::isfinite(scenario.actuator.force_limit) ? scenario.actuator.force_limit : 10.0;
  scales.disturbance_references.assign(disturbances.size(), 0.0);
  const auto steps = static_cast<long long>(std::llround(scenario.duration / scenario.dt));
  const long long stride = std::max(1LL, steps / 2000);
  std::vector<double> magnitudes(disturbances.size(), 0.0);
  for (long long k = 0; k < steps; k += stride) {
    PlantInput input;
    disturbances.apply(static_cast<double>(k) * scenario.dt, scenario.dt, input, magnitudes);
    for (size_t i = 0; i < magnitudes.size(); ++i) {
      scales.disturbance_references[i] = std::max(scales.disturbance_references[i], std::abs(magnitudes[i]));
    }
  }
  for (double& reference : scales.disturbance_references) reference = reference > 0.0 ? reference : 1.0;
  return scales;
}

class FrameRenderer {
 public:
  explicit FrameRenderer(const CompiledScenario& compiled) : scenario_(compiled) {
    const Scenario& s = scenario_.scenario();
    validate_video_settings(s.outputs.video);
    const Disturbances disturbances(s.disturbances, s.model, Eigen::Vector3d(0.0, 0.0, -s.gravity));
    renderer_ = std::make_unique<SceneRenderer>(s.model, disturbances.drawings(), overlay_scales(s, disturbances),
                                                s.outputs.video, s.name, s.initial_state.x);
  }

  py::array_t<std::uint8_t> render(const StepwiseSimulation& simulation) {
    FrameState state;
    state.t = simulation.time();
    state.q = simulation.true_state();
    state.cart_force = simulation.applied_force();
    state.disturbance_values = simulation.disturbance_values();
    renderer_->render(state);
    const int width = renderer_->width();
    const int height = renderer_->height();
    py::array_t<std::uint8_t> frame({height, width, 3});
    std::uint8_t* out = frame.mutable_data();
    const std::uint8_t* rgba = renderer_->rgba();
    // RGBA bottom row first -> RGB top row first (an image's rows, as Gymnasium's frames are).
    for (int row = 0; row < height; ++row) {
      const std::uint8_t* in = rgba + static_cast<size_t>(height - 1 - row) * static_cast<size_t>(width) * 4;
      for (int column = 0; column < width; ++column, in += 4, out += 3) {
        out[0] = in[0];
        out[1] = in[1];
        out[2] = in[2];
      }
    }
    return frame;
  }

 private:
  CompiledScenario scenario_;
  std::unique_ptr<SceneRenderer> renderer_;
};

}  // namespace
#endif

void bind_frames(py::module_& m) {
#if CARTPOLE_WITH_RENDER
  py::class_<FrameRenderer>(m, "FrameRenderer",
                            "FrameRenderer(scenario): frames of a cartpole.Simulation of `scenario`, drawn as its "
                            "videos are (outputs.video: width, height, camera), offscreen with OSMesa.")
      .def(py::init<const CompiledScenario&>(), py::arg("scenario"))
      .def("render", &FrameRenderer::render, py::arg("simulation"),
           "The simulation's current state as an H x W x 3 uint8 RGB array, top row first.");
  m.attr("has_rendering") = true;
#else
  m.attr("has_rendering") = false;
#endif
}

}  // namespace cartpole
