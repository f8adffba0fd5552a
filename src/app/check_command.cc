#include "src/app/check_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "src/check/check_record.h"
#include "src/check/golden.h"
#include "src/check/golden_check.h"
#include "src/check/golden_update.h"
#include "src/check/junit_xml.h"
#include "cartpole/core/error.h"
#include "src/io/atomic_file.h"
#include "src/app/argument_checks.h"

namespace cartpole {
namespace {

struct CheckOptions {
  std::string run_directory;
  std::string golden;
  std::string junit;
  bool update = false;
};

}  // namespace

bool check_run_against_golden(const std::string& run_directory, const std::string& golden_path,
                              const std::string& junit_path) {
  if (!junit_path.empty()) {
    require_parent_directory("--junit", junit_path);
    require_not_a_run_file("--junit", junit_path, run_directory);
  }
  const Golden golden = load_golden(golden_path);
  const CheckReport report = check_run_directory(golden, run_directory);
  std::cout << format_check_table(report);
  try {
    record_check_in_run_directory(report);  // RUN_DIR/golden_check.json, for `cartpole report`
  } catch (const Error& e) {
    std::cerr << "note: the check result is not kept in the run directory: " << e.what() << "\n";
  }
  if (!junit_path.empty()) {
    write_file_atomically(junit_path, junit_xml(report, "golden." + std::filesystem::path(golden_path).stem().string()));
  }
  return report.passed();
}

void update_golden_from_run(const std::string& run_directory, const std::string& golden_path) {
  const GoldenUpdate update = update_golden_file(golden_path, run_directory);
  std::cout << "updated " << golden_path << " from " << run_directory << " (" << update.changed << " changed):\n";
  for (const std::string& line : update.diff) std::cout << "  " << line << "\n";
}

void add_check_command(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* check = app.add_subcommand("check", "Compare a run's metrics.json with a golden file");
  check->add_option("run_dir", options->run_directory, "Run directory (from cartpole run --out)")->required();
  check->add_option("--golden,-g", options->golden, "Golden file (JSON) with expected values and tolerances")
      ->required()
      ->check(non_empty_path());
  CLI::Option* junit = check->add_option("--junit", options->junit, "Also write the result as JUnit XML to this file")
      ->check(non_empty_path());
  CLI::Option* update = check->add_flag("--update", options->update,
                  "Rewrite the golden's expected values from this run (tolerances and 'why' are kept)");
  check->callback([options, junit, update] {
    require_not_given_with(junit, update, "--update rewrites the golden and checks nothing, so there is no result to write");
    if (options->update) {
      update_golden_from_run(options->run_directory, options->golden);
      return;
    }
    if (!check_run_against_golden(options->run_directory, options->golden, options->junit)) {
      throw CLI::RuntimeError(kCheckFailedExitCode);
    }
  });
}

}  // namespace cartpole
