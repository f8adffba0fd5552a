#include "src/app/plot_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "src/app/argument_checks.h"
#include "src/app/optional_modules.h"
#if CARTPOLE_WITH_PLOTS
#include "src/plot/figure.h"
#include "src/plot/run_plots.h"
#include "src/run/saved_run.h"
#endif

namespace cartpole {
namespace {

struct PlotOptions {
  std::string run_directory;
  std::string out;
  std::string size = "1000x600";
  std::vector<std::string> formats = {"png", "svg"};
};

#if CARTPOLE_WITH_PLOTS
// "1000x600" -> {1000, 600}.
std::pair<int, int> parse_size(const std::string& text) {
  const size_t x = text.find('x');
  try {
    size_t used_w = 0, used_h = 0;
    if (x != std::string::npos) {
      const int w = std::stoi(text.substr(0, x), &used_w);
      const int h = std::stoi(text.substr(x + 1), &used_h);
      if (used_w == x && used_h == text.size() - x - 1 && w >= kMinPlotPixels && h >= kMinPlotPixels &&
          w <= kMaxPlotPixels && h <= kMaxPlotPixels) {
        return {w, h};
      }
    }
  } catch (const std::exception&) {
  }
  throw Error("--size: expected WIDTHxHEIGHT in pixels, " + std::to_string(kMinPlotPixels) + " to " +
              std::to_string(kMaxPlotPixels) + " a side, e.g. 1000x600 (got '" + text + "')");
}
#endif

}  // namespace

void add_plot_command(CLI::App& app) {
  auto options = std::make_shared<PlotOptions>();
  CLI::App* plot = app.add_subcommand("plot", "Plot a saved run's figures (PNG/SVG via PLplot)");
  plot->add_option("run_dir", options->run_directory, "Run directory (from cartpole run --out)")->required();
  plot->add_option("--out,-o", options->out, "Directory for the plots (default RUN_DIR/plots)")
      ->check(non_empty_path());
  plot->add_option("--size", options->size, "Plot size in pixels, WIDTHxHEIGHT")->capture_default_str();
  plot->add_option("--format", options->formats, "Formats to write (repeatable)")
      ->check(one_of({"png", "svg"}))
      ->capture_default_str();
  plot->callback([options] {
#if !CARTPOLE_WITH_PLOTS
    throw Error(std::string("plot: ") + kBuiltWithoutPlots);
#else
    RunPlotOptions plot_options;
    std::tie(plot_options.width, plot_options.height) = parse_size(options->size);
    plot_options.formats.clear();
    for (const std::string& f : options->formats) plot_options.formats.push_back(f == "png" ? PlotFormat::png : PlotFormat::svg);
    const SavedRun saved = load_saved_run(options->run_directory);
    const std::string directory =
        options->out.empty() ? (std::filesystem::path(options->run_directory) / "plots").string() : options->out;
    for (const std::string& path : write_run_plots(saved.tape, saved.scenario.name, directory, plot_options)) {
      std::cout << "wrote " << path << "\n";
    }
#endif
  });
}

}  // namespace cartpole
