// The campaign core for cartpole.campaign (python/cartpole/campaign.py): run a campaign file into
// a directory, and read a campaign directory back through CampaignDatabase, which verifies it.
#include <pybind11/stl.h>

#include <filesystem>

#include "src/campaign/campaign_database.h"
#include "cartpole/campaign/campaign_file.h"
#include "cartpole/campaign/campaign_runner.h"
#include "src/campaign/run_evaluation.h"
#include "src/campaign/campaign_summary.h"
#include "src/io/run_report.h"
#include "python/src/bindings.h"
#include "src/scenario/scenario.h"

namespace py = pybind11;

namespace cartpole {
namespace {

void require_no_run_directory(const std::string& out) {
  if (std::filesystem::exists(std::filesystem::path(out) / "scenario.yaml") ||
      std::filesystem::exists(std::filesystem::path(out) / "telemetry.csv")) {
    throw Error("campaign.run(out=" + out + "): holds a run directory (scenario.yaml, telemetry.csv); a campaign's "
                "files would mix with it: use another directory");
  }
}

// Runs (or resumes) the campaign; returns {ran, skipped, crashed, isolation}. `isolation` "" is
// the automatic choice, which takes threads when no cartpole executable is known to run
// processes; `executable` "" is none.
py::dict run(const std::string& file, const std::string& out, int workers, const std::string& keep,
             const std::string& isolation, const std::string& executable) {
  const Campaign campaign = load_campaign(file);
  require_no_run_directory(out);
  CampaignRunOptions options;
  options.out = out;
  options.workers = workers;
  options.keep = keep_telemetry_from_string(keep);
  options.worker_executable = executable;
  if (isolation.empty()) {
    options.isolation = executable.empty() ? CampaignIsolation::thread : CampaignIsolation::automatic;
  } else {
    options.isolation = isolation_from_string(isolation);
    if (options.isolation == CampaignIsolation::process && executable.empty()) {
      throw Error("campaign.run(isolation='process'): process workers are `cartpole` executables, and none is "
                  "known: pass executable='/path/to/cartpole' or set CARTPOLE_EXECUTABLE (or isolation='thread')");
    }
  }
  CampaignRunReport report;
  {
    // Scenario controllers run on the worker threads (a Python one takes the GIL per call), or in
    // worker processes.
    const py::gil_scoped_release released;
    report = run_campaign(campaign, options);
    write_campaign_summary(CampaignDatabase::open_existing(out), out);
  }
  py::dict result;
  result["ran"] = report.ran;
  result["skipped"] = report.skipped;
  result["crashed"] = report.crashed;
  result["isolation"] = to_string(report.isolation);
  return result;
}

// The runs table as rows, every value a Python value (metrics without a value: None).
py::dict load(const std::string& directory) {
  const CampaignDatabase database = CampaignDatabase::open_existing(directory);
  py::list rows;
  for (const RunRecord& r : database.records()) {
    py::dict row;
    row["run_index"] = r.index;
    row["configuration"] = r.configuration;
    row["seed"] = r.seed;
    for (const auto& [key, text] : r.values) row[py::str("vary." + key)] = text;
    row["status"] = r.status;
    row["passed"] = r.passed;
    row["wall_time_s"] = r.wall_time;
    row["message"] = r.message;
    for (const auto& [name, value] : r.metrics) {
      row[py::str("metric." + name)] = value ? py::object(py::float_(*value)) : py::object(py::none());
    }
    rows.append(row);
  }
  py::dict loaded;
  loaded["rows"] = rows;
  loaded["summary"] = py::module_::import("json").attr("loads")(json_text(campaign_summary(database)));
  loaded["name"] = database.campaign().name;
  loaded["file"] = database.meta("file");
  return loaded;
}

std::string show(const std::string& directory, long long index, bool compare) {
  const CampaignDatabase database = CampaignDatabase::open_existing(directory);
  return resolved_scenario_of_run(database.campaign(), index, compare);
}

}  // namespace

void bind_campaign(py::module_& m) {
  m.def("_campaign_run", &run, py::arg("file"), py::arg("out"), py::arg("workers"), py::arg("keep_telemetry"),
        py::arg("isolation"), py::arg("executable"),
        "cartpole.campaign.run's core: runs or resumes the campaign FILE into OUT; returns {ran, skipped, crashed, "
        "isolation}.");
  m.def("_campaign_load", &load, py::arg("directory"),
        "cartpole.campaign.load's core: the verified runs table as rows, the summary, the campaign's name and file.");
  m.def("_campaign_show", &show, py::arg("directory"), py::arg("index"), py::arg("compare"),
        "cartpole.campaign.Campaign.show's core: run INDEX's fully resolved scenario as YAML.");
}

}  // namespace cartpole
