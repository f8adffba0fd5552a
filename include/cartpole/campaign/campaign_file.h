// A validation campaign (campaigns/*.yaml): a base scenario, the keys to vary (grid axes and/or
// random draws), the criteria a run must meet, and optionally a second controller to run on the
// same draws. load_campaign() validates everything up front with file:line errors, including
// that every varied key is one the base scenario accepts.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "cartpole/scenario/compiled_scenario.h"

namespace cartpole {

class DistributionRecipe;  // src/campaign/distribution_registry.h

// Grid axes (values, linspace, logspace) list their values; random axes draw one value per run
// from a registered distribution; a search axis bisects its number (src/campaign/search_axis.h).
enum class AxisKind { values, random, search };

// One varied scenario key. Grid axes list their values; random axes draw one value per run; a
// search axis finds the pass/fail boundary of its number by bisection in every grid point.
struct CampaignAxis {
  std::string key;    // a scenario key path, as `--set` takes it ("model_overrides.links.pole.mass")
  std::string where;  // "file:line: vary[i].key" of the axis, for messages naming it in passing
  SourceLocation location;  // the same place as data: the axis's own errors are located at it
  AxisKind kind = AxisKind::values;
  std::vector<std::string> values;  // grid: the values, each as YAML text (scalars or mappings)
  // random: the distribution's registered name ("uniform", `cartpole list distributions`) and
  // what draws from it.
  std::string distribution_name;
  std::shared_ptr<const DistributionRecipe> distribution;
  double lower = 0.0, upper = 0.0;  // search: the bracket
  double tolerance = 0.0;           // search: the final bracket's width at most (absolute, in the key's unit)
  bool grid() const { return kind == AxisKind::values; }
  bool random() const { return kind == AxisKind::random; }
};

// The axis's kind as the results database records it (`axis_kinds`): "grid", the distribution's
// name ("uniform", "normal", "lognormal", "choice", ...) or "search".
std::string axis_kind_name(const CampaignAxis& axis);

// A bound on a metric (by its registered name): the run passes when min <= value <= max.
struct MetricBound {
  std::string metric;
  std::optional<double> min, max;
  std::string where;
};

struct InputFile {
  std::string path;  // absolute
  std::string sha256;
  bool operator==(const InputFile&) const = default;
};

struct Campaign {
  std::string file;
  std::string name;
  std::string description;
  std::string base;    // the base scenario, absolute path
  // `cartpole campaign --set`: overrides of the base before every run's own, in order. Part of the
  // campaign's identity (the resolved text lists them as `set`).
  std::vector<std::string> base_overrides;
  // The base compiled once with base_overrides (null in a campaign read back from a database):
  // every run's scenario is derived from it (compile_run), so no run re-reads a file.
  std::shared_ptr<const CompiledScenario> base_scenario;
  std::uint64_t seed = 0;
  std::vector<CampaignAxis> axes;  // in file order
  long long samples = 0;           // random draws per grid point; 0: one run per grid point
  std::vector<std::string> pass_statuses{"completed"};
  std::vector<MetricBound> pass;
  // compare: overrides (key, YAML text) that make the second configuration of each paired run.
  std::vector<std::pair<std::string, std::string>> compare;
  std::string resolved_text;  // the resolved campaign, YAML; its digest identifies the campaign
  // Every file a run can read (scenario_input_files() of the base, of the base with each axis
  // value that is not a number and of the compare configuration: models, nominal URDFs, plugin
  // libraries named anywhere), sorted by path, with the SHA-256 of its bytes.
  std::vector<InputFile> input_files;
  std::string inputs_digest;  // SHA-256 of input_files_json()
  // The controller types of the scenarios loaded to find input_files (e.g. {"lqr", "plugin"}):
  // what `--isolation` chooses by. Empty in a campaign read back from a database.
  std::set<std::string> controller_types;
  std::string digest;         // SHA-256 of resolved_text and inputs_digest: identifies the campaign

  long long grid_points() const;  // product of the grid axes' sizes (1 with none)
  // Runs per grid point: max(samples, 1), or a search axis's probe slots (search_probe_slots()).
  long long runs_per_point() const;
  long long runs() const;         // per configuration: grid_points × runs_per_point
  // The search axis (at most one), or null.
  const CampaignAxis* search_axis() const;
  bool has_compare() const { return !compare.empty(); }
  // input_files as JSON ([[sha256, path], ...]): what a results database records of them.
  std::string input_files_json() const;
  // A run's scenario: the base with base_overrides, then `run_overrides`. Equal to compiling the
  // base file afresh with both; from base_scenario when there is one.
  CompiledScenario compile_run(const std::vector<std::string>& run_overrides) const;
};

// What changed between the input files a campaign database recorded (input_files_json() of the
// campaign then) and `campaign`'s now: "FILE has changed" for the first that differs, or that is
// read now and was not then, or was read then and is not now; "" when they are the same.
std::string changed_input_file(const Campaign& campaign, const std::string& recorded_json);

// Throws cartpole::Error "file:line: key: what was expected, what was found" for every mistake.
// `base_overrides`: the command line's --set for the base scenario (Campaign::base_overrides).
Campaign load_campaign(const std::string& path, const std::vector<std::string>& base_overrides = {});

// How a database's campaign (its file and resolved text) differs from `campaign` in --set alone:
// " with --set A (now --set B)", or "" when the files differ or the overrides are the same.
std::string base_overrides_difference(const std::string& recorded_file, const std::string& recorded_text,
                                      const Campaign& campaign, const std::string& where);

// A campaign's identity: SHA-256 of its resolved text and of its input files' digest (what a
// results database keeps and checks on open).
std::string campaign_digest(const std::string& resolved_text, const std::string& inputs_digest);

// The campaign a results database describes, from the resolved text it keeps (`where` names it in
// messages): axes, samples, seed, criteria and compare, with no check against the base scenario
// (which may be gone or changed where the results are read) and no digest.
Campaign read_resolved_campaign(const std::string& resolved_text, const std::string& where);

}  // namespace cartpole
