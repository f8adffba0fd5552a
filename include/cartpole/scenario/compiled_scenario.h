// A compiled scenario: a scenario file read once, its --set overrides applied, every section
// validated into typed settings and recipes, its model loaded with model_overrides applied, and
// its RunLayout computed. Immutable and cheap to copy (shared), so one compiled scenario feeds any
// number of runs, threads included. It is what a run takes (run_scenario), and what the CLI's
// run/render/plot/report and the campaign runner compile.
//
// A campaign compiles its base once and derives each run with with_overrides(): the run's
// overrides are applied to the parsed base (after the base's own), and the models come from the
// base's reads, so no file is read again and the result equals compiling the file afresh with
// all the overrides. (The split follows MuJoCo's model/data: a compiled, immutable model, and a
// RunState (cartpole/sim/run_state.h) for everything that changes.)
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cartpole/model/model_description.h"
#include "cartpole/scenario/run_layout.h"

namespace cartpole {

class ScenarioSource;
// The typed settings of every section (src/scenario/scenario.h): complete in the library's own
// code, opaque to users of the installed headers, who read a compiled scenario through the
// accessors below (the small-API choice of Box2D v3 and MuJoCo: types users do not need to
// spell stay private, so they can change without breaking anyone).
struct Scenario;

class CompiledScenario {
 public:
  // Empty: holds no scenario (a ScenarioRun before its run); every accessor below needs one.
  CompiledScenario() = default;

  // The typed settings (the library's own code; the `resolved` tree holds every field).
  const Scenario& scenario() const { return *scenario_; }
  const Scenario* operator->() const { return scenario_.get(); }
  const std::string& file() const;  // as given
  const std::string& name() const;
  double duration() const;  // s
  double dt() const;        // s, the physics step
  std::uint64_t seed() const;
  const std::string& controller_type() const;  // a name in the controller registry
  // The model every part of the run uses: the URDF with model_overrides applied.
  const ModelDescription& model() const;
  const RunLayout& layout() const { return *layout_; }
  // The --set overrides this was compiled with, in order ("key.path=value").
  const std::vector<std::string>& overrides() const { return overrides_; }
  // The resolved scenario as YAML text (what a run directory's scenario.yaml holds).
  std::string resolved_yaml() const;

  // The same file with `more` overrides after this one's, from the file and models already read.
  // Throws cartpole::Error as compile_scenario() does.
  CompiledScenario with_overrides(const std::vector<std::string>& more) const;

 private:
  friend CompiledScenario compile_scenario(const std::string&, const std::vector<std::string>&);
  friend CompiledScenario compile_scenario(Scenario);

  std::shared_ptr<const Scenario> scenario_;
  std::shared_ptr<const RunLayout> layout_;
  std::shared_ptr<const ScenarioSource> source_;  // null for a scenario built in code
  std::vector<std::string> overrides_;
};

// Reads, validates and compiles a scenario file. `overrides` are "dotted.key=value" strings as
// --set gives them, applied before validation (value parsed as YAML). Throws cartpole::Error
// naming the file, the key, what was expected and what was found.
CompiledScenario compile_scenario(const std::string& file, const std::vector<std::string>& overrides = {});

// A scenario built or edited in code (tests, embedding programs): its model is loaded if empty and
// its layout computed. It cannot derive runs with with_overrides() (there is no file to apply them
// to); that throws cartpole::Error.
CompiledScenario compile_scenario(Scenario scenario);

}  // namespace cartpole
