#include "src/app/override_files.h"
#include "src/app/run_command.h"

#include <unistd.h>

#include <cstdio>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "src/app/argument_checks.h"
#include "src/app/check_command.h"
#include "src/app/interruption.h"
#include "src/app/optional_modules.h"
#include "src/app/run_state_options.h"
#include "src/check/golden.h"
#include "cartpole/core/error.h"
#include "src/core/interrupted.h"
#include "src/core/video_settings.h"
#include "src/io/directory_lock.h"
#include "src/io/run_video_record.h"
#include "cartpole/run/scenario_run.h"
#if CARTPOLE_WITH_PLOTS
#include "src/plot/run_plots.h"
#endif
#if CARTPOLE_WITH_RENDER
#include "render/run_video.h"
#include "render/scene_renderer.h"
#include "src/scenario/scenario.h"
#include "src/sim/simulator.h"
#endif

namespace cartpole {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out;
  std::vector<std::string> overrides;
  std::vector<std::string> package_paths;  // --package-path: for the video's package:// meshes
  bool quiet = false;
  std::string check_golden;   // --check: check the run against this golden
  std::string update_golden;  // --update-golden: rewrite this golden from the run
  bool plots = false;         // --plots: write DIR/plots/
  bool video = false;         // --video [PATH]: write the run's video (default DIR/video.mp4)
  std::string video_path;
  RunStateCommandLine states;  // --save-state-at, --from-state
  int video_threads = 0;      // --threads: the video's render threads; 0: the default
};

void print_summary(const ScenarioRun& run, const std::string& out) {
  const BalanceMetrics& m = run.metrics;
  std::printf("scenario   %s (%s, %s)\n", run.scenario->name.c_str(), run.plant_label.c_str(),
              run.scenario->controller_type.c_str());
  std::printf("status     %s at t = %.3f s%s%s\n", to_string(run.result.status).c_str(), run.result.t_end,
              run.result.message.empty() ? "" : ": ", run.result.message.c_str());
  std::printf("theta      peak %.4g rad, undershoot %.4g rad, rms %.4g rad, iae %.4g rad*s\n",
              m.value("theta_peak_abs"), m.value("theta_undershoot"), m.value("theta_rms"), m.value("theta_iae"));
  std::printf("force      max %.4g N, integral F^2 %.4g N^2*s\n", m.value("force_max_abs"), m.value("force_sq_integral"));
  std::printf("cart       x(end) %.4g m, x_dot(end) %.4g m/s\n", m.value("cart_x_final"), m.value("cart_x_dot_final"));
  std::printf("speed      %.3g s simulated in %.3g s (%.0fx real time)\n", run.result.t_end, run.wall_time,
              run.wall_time > 0 ? run.result.t_end / run.wall_time : 0.0);
  std::printf("outputs    %s/{telemetry.csv, metrics.json, run.json, scenario.yaml}\n", out.c_str());
  if (run.continued_from) {
    std::printf("state      continued from %s at t = %.6g s (telemetry and metrics from there on)\n",
                run.continued_from->file.c_str(), run.continued_from->time);
  }
  for (const RunStateFileUse& saved : run.saved_states) {
    std::printf("state      saved at t = %.6g s to %s\n", saved.time, saved.file.c_str());
  }
}

std::string format_seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", seconds);
  return text;
}

std::string format_gib(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", bytes / (1024.0 * 1024.0 * 1024.0));
  return text;
}

// telemetry.csv's size is known before the run: refuse one the file system cannot hold, rather
// than failing hours into a long run (each number takes at most 24 characters and a separator).
void check_room_for_telemetry(const CompiledScenario& compiled, const std::string& out) {
  const Scenario& scenario = compiled.scenario();
  const double steps = std::round(scenario.duration / scenario.dt);
  const double rows = std::floor(steps / scenario.outputs.telemetry_decimation) + 2.0;
  const double columns = 18.0 + static_cast<double>(compiled.layout().disturbance_columns.size()) +
                         static_cast<double>(compiled.layout().controller_channels.size());
  const double bytes = rows * columns * 25.0;
  std::filesystem::path existing = std::filesystem::absolute(out);
  while (!existing.empty() && !std::filesystem::exists(existing)) existing = existing.parent_path();
  std::error_code error;
  const std::filesystem::space_info space = std::filesystem::space(existing, error);
  if (error || bytes <= static_cast<double>(space.available)) return;
  throw Error(scenario.file + ": outputs.telemetry_decimation: telemetry.csv would take up to " + format_gib(bytes) +
              " GiB (" + std::to_string(static_cast<long long>(rows)) + " rows of " +
              std::to_string(static_cast<long long>(columns)) + " columns), and " + existing.string() + " has " +
              format_gib(static_cast<double>(space.available)) +
              " GiB free: write every n-th row (outputs.telemetry_decimation: n) or free space");
}

void execute(const RunOptions& options) {
  // The command line's own files first: a typo there must not cost a run.
  std::error_code no_such_path;  // a name the file system refuses is reported when the directory is made
  if (std::filesystem::exists(std::filesystem::path(options.out) / "campaign.sqlite", no_such_path)) {
    throw Error("--out " + options.out + ": holds a cartpole campaign (campaign.sqlite); a run's files would mix "
                "with it: use another directory");
  }
  require_directories("--package-path", options.package_paths);
  if (!options.check_golden.empty()) load_golden(options.check_golden);
  if (!options.update_golden.empty()) load_golden(options.update_golden);
  if (!options.video_path.empty()) {
    require_parent_directory("--video", options.video_path);
    require_not_a_run_file("--video", options.video_path, options.out);
  }
  const CompiledScenario compiled = compile_scenario(options.scenario, options.overrides);
  const Scenario& scenario = compiled.scenario();
  // The video's settings: the scenario's, with the command line's package paths after its own.
  VideoSettings video_settings = scenario.outputs.video;
  video_settings.package_paths.insert(video_settings.package_paths.end(), options.package_paths.begin(),
                                      options.package_paths.end());
  const bool video = options.video || scenario.outputs.video.enabled;
  if (options.video_threads > 0 && !video) {
    throw Error("--threads " + std::to_string(options.video_threads) +
                ": the video's render threads apply only with --video (or outputs.video.enabled)");
  }
  if (!video && !options.package_paths.empty()) {
    throw Error("--package-path: only with a video (--video, or outputs.video.enabled in the scenario): the run itself "
                "reads no meshes");
  }
  // Fail before simulating.
#if CARTPOLE_WITH_RENDER
  if (video) {
    validate_video_settings(video_settings);
    check_mesh_visuals(scenario.model, video_settings.package_paths);
  }
#else
  if (video) {
    throw Error((options.video ? std::string("--video") : scenario.file + ": outputs.video.enabled") + ": " +
                kBuiltWithoutRender);
  }
#endif
#if !CARTPOLE_WITH_PLOTS
  if (options.plots) throw Error(std::string("--plots: ") + kBuiltWithoutPlots);
#endif
  if (scenario.stream_tape) {
    // A streamed run never holds its whole tape, which plots and video are made from.
    const std::string why = "the run streams its tape to disk (in memory it would take " +
                            format_gib(scenario.tape_bytes) + " GiB; outputs.streaming: " + scenario.outputs.streaming +
                            "): plot or film a shorter run" +
                            (scenario.outputs.streaming == "always" ? ", or this one with outputs.streaming: auto" : "");
    if (options.plots) throw Error("--plots: " + why);
    if (video) throw Error((options.video ? std::string("--video") : scenario.file + ": outputs.video.enabled") + ": " + why);
  }
  const RunStatePlan states(options.states, scenario, options.out);
  check_room_for_telemetry(compiled, options.out);
  if (interrupted()) throw Interrupted(options.scenario + ": before the run started: nothing was written");
  const bool show_progress = !options.quiet && ::isatty(STDERR_FILENO) != 0;
  std::function<void(double)> progress;
  if (show_progress) {
    progress = [](double fraction) { std::fprintf(stderr, "\r  running... %3.0f%%", 100.0 * fraction); };
  }
  const DirectoryLock lock(options.out, "cartpole run " + options.scenario);
  // SIGINT and SIGTERM stop the simulation at the next step (status interrupted); the outputs
  // are then written in full, and plots and video are skipped (exit 3). During the video it
  // stops at the next frame and leaves no video file.
  std::optional<StreamedTelemetry> telemetry;
  if (scenario.stream_tape) telemetry.emplace(compiled, options.out);
  ScenarioRun run;
  try {
    run = run_scenario(compiled, nullptr, states.options(), &interruption_flag(), progress,
                       telemetry ? telemetry->rows() : RowSink{});
  } catch (const RunStateMismatch& mismatch) {
    states.refuse(mismatch.what());
  }
  states.finish(run);
  if (show_progress) std::fprintf(stderr, "\r%20s\r", "");
  if (telemetry) telemetry->commit();
  write_run_outputs(run, options.out);
  if (!options.quiet) print_summary(run, options.out);
  if (interrupted()) {
    throw Interrupted(std::string(run.result.status == RunStatus::interrupted ? "the run stopped" : "the run completed") +
                      " at t = " + format_seconds(run.result.t_end) + " s; its outputs are written in " + options.out +
                      (options.plots || video ? "; plots and video skipped" : ""));
  }
  if (options.quiet && run.result.status != RunStatus::completed) {
    // Quiet, yet an early end is never silent: one line on stderr (metrics.json has it too).
    std::fprintf(stderr, "%s: %s at t = %.6g s: %s\n", options.scenario.c_str(), to_string(run.result.status).c_str(),
                 run.result.t_end, run.result.message.c_str());
  }
  // A run that ended at its first step (diverged at t = 0) has one telemetry row: nothing to plot
  // or animate, which is the run's outcome (exit 3 below), not a bad input.
  const bool single_row = run.result.tape.rows() < 2;
  if (single_row && (options.plots || video)) {
    std::fprintf(stderr, "%s: plots and video skipped: the run ended at t = 0 s with a single telemetry row\n",
                 options.scenario.c_str());
  }
#if CARTPOLE_WITH_PLOTS
  if (options.plots && !single_row) {
    const std::vector<std::string> plots =
        write_run_plots(run.result.tape, run.scenario->name, (std::filesystem::path(options.out) / "plots").string());
    if (!options.quiet) std::printf("plots      %zu files in %s/plots\n", plots.size(), options.out.c_str());
  }
#endif
#if CARTPOLE_WITH_RENDER
  if (video && !single_row) {
    const std::string path =
        options.video_path.empty() ? default_video_path(options.out, run.scenario->outputs.video) : options.video_path;
    const VideoStatistics stats =
        write_run_video(run.model, run.disturbance_drawings, run.scenario->name, run.result.tape,
                        video_settings, path, &interruption_flag(),
                        options.video_threads > 0 ? options.video_threads : default_video_threads());
    record_video_in_run_json(options.out, {path, stats.frames, stats.threads, stats.gl_renderer});
    if (!options.quiet) {
      std::printf("video      %s (%ld frames in %.2f s, %d render threads, %s)\n", path.c_str(), stats.frames,
                  stats.total_seconds, stats.threads, stats.gl_renderer.c_str());
    }
  }
#endif
  if (!options.update_golden.empty()) update_golden_from_run(options.out, options.update_golden);
  // With --check the verdict is the golden's (it states the expected status, early ends included).
  if (!options.check_golden.empty()) {
    if (!check_run_against_golden(options.out, options.check_golden, "")) throw CLI::RuntimeError(kCheckFailedExitCode);
    return;
  }
  if (run.result.status != RunStatus::completed) throw CLI::RuntimeError(3);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run a scenario and write its outputs to a directory");
  run->add_option("scenario", options->scenario, "Scenario file (YAML)")->required();
  run->add_option("--out,-o", options->out, "Output directory (created if missing)")->required()
      ->check(non_empty_path());
  run->add_option("--set", options->overrides, "Override a scenario value: key.path=value, or key.path=@FILE for a YAML file's value (repeatable)");
  run->add_option("--package-path", options->package_paths,
                  "Directory holding packages for the video's package://NAME/... meshes, or a package root "
                  "(repeatable)")
      ->check(non_empty_path());
  run->add_flag("--quiet,-q", options->quiet, "No progress line and no summary");
  run->add_option("--check", options->check_golden, "Check the run against a golden file (exit 2 on a failure)")
      ->check(non_empty_path());
  run->add_option("--update-golden", options->update_golden,
                  "Rewrite a golden file's expected values from this run (tolerances are kept)")
      ->check(non_empty_path());
  run->add_flag("--plots", options->plots, "Also write the run's figures (PNG, SVG) to DIR/plots");
  CLI::Option* video = run->add_option("--video", options->video_path,
                                       "Also write the run's video (outputs.video settings) to PATH, "
                                       "default DIR/video.mp4")->expected(0, 1);
  add_run_state_options(*run, options->states);
  run->add_option("--threads", options->video_threads,
                  "With --video: render threads, each with its own OSMesa context (default 1: llvmpipe already renders on every core)")
      ->check(whole_number_in(1, kMaxVideoThreads));
  run->callback([options, video] {
    options->video = video->count() > 0;
    options->overrides = expand_override_files(options->overrides);
    execute(*options);
  });
}

}  // namespace cartpole
