// cartpole.run() and cartpole.RunResult.
#include <pybind11/stl.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>

#include "cartpole/core/error.h"
#include "src/io/directory_lock.h"
#include "src/io/run_report.h"
#include "src/io/run_video_record.h"
#include "python/src/bindings.h"
#include "python/src/scenario_core.h"
#include "python/src/python_controller.h"
#include "python/src/tape_arrays.h"
#if CARTPOLE_WITH_RENDER
#include "render/run_video.h"
#endif

namespace py = pybind11;

namespace cartpole {
namespace {

struct PythonRunResult {
  std::shared_ptr<const ScenarioRun> run;
  std::optional<std::string> run_dir;
  std::optional<std::string> video;
};

// Ctrl-C in Python during a run: the progress callback (about every 1 % of the run) asks Python
// for pending signals; one stops the run at the next step and is raised once it returned.
struct SignalWatch {
  std::atomic<bool> stop{false};
  bool raised = false;
  std::function<void(double)> progress() {
    return [this](double) {
      const py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        raised = true;
        stop = true;
      }
    };
  }
};

PythonRunResult run(const CompiledScenario& compiled, const py::object& controller, const std::optional<std::string>& out,
                    bool video) {
  const Scenario& scenario = compiled.scenario();
  if (video && !out) throw Error("run(video=True): a video needs out= (the run directory it is written to)");
#if !CARTPOLE_WITH_RENDER
  if (video) throw Error("run(video=True): this cartpole was built without render/ (CARTPOLE_WITH_RENDER=OFF)");
#else
  if (video) validate_video_settings(scenario.outputs.video);
#endif
  if (video && scenario.stream_tape) {
    throw Error("run(video=True): the run streams its tape to disk (outputs.streaming: " + scenario.outputs.streaming +
                "), and a video is made from the whole tape: film a shorter run");
  }
  if (out && std::filesystem::exists(std::filesystem::path(*out) / "campaign.sqlite")) {
    throw Error("run(out=" + *out + "): holds a cartpole campaign (campaign.sqlite); a run's files would mix with it: "
                "use another directory");
  }
  std::optional<DirectoryLock> lock;
  if (out) lock.emplace(*out, "cartpole.run (Python) " + scenario.file);
  std::unique_ptr<PythonController> wrapped;
  if (!controller.is_none()) wrapped = std::make_unique<PythonController>(controller, "run(controller=...)");
  SignalWatch signals;
  // A streamed run's telemetry.csv is written as it goes (its tape keeps the last chunk only).
  std::optional<StreamedTelemetry> telemetry;
  if (out && scenario.stream_tape) telemetry.emplace(compiled, *out);
  const RowSink rows = telemetry ? telemetry->rows() : RowSink{};
  auto result = std::make_shared<ScenarioRun>();
  if (wrapped) {
    // The controller's methods run on this thread: the GIL stays held.
    *result = run_compiled_scenario(compiled, wrapped.get(), &signals.stop, signals.progress(), rows);
  } else {
    const py::gil_scoped_release released;
    *result = run_compiled_scenario(compiled, nullptr, &signals.stop, signals.progress(), rows);
  }
  if (signals.raised) throw py::error_already_set();
  if (telemetry) telemetry->commit();
  PythonRunResult python;
  if (out) {
    write_run_outputs(*result, *out);
    python.run_dir = std::filesystem::absolute(*out).string();
#if CARTPOLE_WITH_RENDER
    if (video && result->result.tape.rows() >= 2) {
      const std::string path = default_video_path(*out, scenario.outputs.video);
      const py::gil_scoped_release released;
      const VideoStatistics stats = write_run_video(result->model, result->disturbance_drawings, scenario.name,
                                                    result->result.tape, scenario.outputs.video, path, nullptr,
                                                    default_video_threads());
      record_video_in_run_json(*out, {path, stats.frames, stats.threads, stats.gl_renderer});
      python.video = path;
    }
#endif
  }
  python.run = std::move(result);
  return python;
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<PythonRunResult>(m, "RunResult", "The outcome of cartpole.run(): status, metrics, the tape as numpy arrays.")
      .def_property_readonly("status", [](const PythonRunResult& r) { return to_string(r.run->result.status); },
                             "'completed', 'fell', 'diverged', 'track_limit', 'interrupted' or 'error' (the "
                             "controller's own code failed: a Python exception)")
      .def_property_readonly("message", [](const PythonRunResult& r) { return r.run->result.message; },
                             "why the run ended early ('' when completed); for 'error' the controller, the time and the "
                             "Python traceback")
      .def_property_readonly("t_end", [](const PythonRunResult& r) { return r.run->result.t_end; }, "s")
      .def_property_readonly("metrics", [](const PythonRunResult& r) {
            return py::module_::import("json").attr("loads")(json_text(metrics_json(r.run->result, r.run->metrics)));
          }, "what metrics.json holds, as a dict (status, t_end, message, metrics, windows, ...)")
      .def_property_readonly("tape", [](const PythonRunResult& r) { return tape_arrays(r.run->result.tape, r.run); },
                             "dict of read-only numpy arrays, one per telemetry.csv column without its unit ('t', 'x', "
                             "'theta', 'sensed_theta', 'force_applied', 'ctrl_<channel>', ...): views of the tape, no copy")
      .def_property_readonly("run_dir", [](const PythonRunResult& r) { return r.run_dir; },
                             "the run directory (absolute) when run(out=...) wrote one, else None")
      .def_property_readonly("video", [](const PythonRunResult& r) { return r.video; },
                             "the video's path when run(video=True) wrote one, else None")
      .def_property_readonly("streamed", [](const PythonRunResult& r) { return r.run->streamed; },
                             "True when the run streamed its tape (outputs.streaming): `tape` then holds the last "
                             "chunk of rows only; the metrics are of the whole run, and run(out=...) wrote every row")
      .def_property_readonly("plant", [](const PythonRunResult& r) { return r.run->plant_label; }, "'bullet (rk4)', ...")
      .def_property_readonly("controller_type", [](const PythonRunResult& r) { return r.run->controller_type; },
                             "the controller that ran: the scenario's type ('pd', ...) or 'python'")
      .def_property_readonly("wall_time", [](const PythonRunResult& r) { return r.run->wall_time; }, "s spent simulating")
      .def("__repr__", [](const PythonRunResult& r) {
        return "<cartpole.RunResult " + to_string(r.run->result.status) + " at t = " + std::to_string(r.run->result.t_end) +
               " s>";
      });

  m.def("run", &run, py::arg("scenario"), py::arg("controller") = py::none(), py::arg("out") = py::none(),
        py::arg("video") = false,
        R"(run(scenario, controller=None, out=None, video=False) -> RunResult

Runs a compiled scenario (cartpole.compile) to its end, as `cartpole run` does.

controller  None: the scenario's own controller. Otherwise any object with reset() and
            update(sensed) -> force [N] (sensed: a cartpole.Sensed, the sensors' output only),
            and optionally channels() -> {name: value} for ctrl_<name> telemetry; it is called at
            the scenario's control rate. An exception in it ends the run with status 'error'
            (message: the controller, the time, the traceback); a non-finite force ends it
            'diverged', as for a built-in controller.
out         a directory: writes the same run directory as `cartpole run --out` (telemetry.csv,
            metrics.json, run.json, scenario.yaml, model/), which `cartpole check`, `plot`,
            `render` and `report` read.
video       with out: also writes the video (outputs.video settings) into it.

Raises cartpole.Error for bad input (a directory another process writes, a video without out).)");
}

}  // namespace cartpole
