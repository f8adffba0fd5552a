#include "src/report/media.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cartpole/core/error.h"
#if CARTPOLE_WITH_PLOTS
#include "src/plot/run_plots.h"
#endif

namespace cartpole::report_detail {
namespace fs = std::filesystem;

TemporaryDirectory::TemporaryDirectory(const std::string& prefix) {
  std::string pattern = (fs::temp_directory_path() / (prefix + "XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) throw Error(pattern + ": cannot create a temporary directory");
  path_ = pattern;
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code error;
  fs::remove_all(path_, error);
}

std::string read_binary_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {
// The order the figures are made in (run_plots.h); any others after them, by name.
const std::vector<std::string> kFigureOrder = {"pole_angle", "angular_velocity", "phase_plane",
                                               "control_signal", "cart_position", "adaptive_signals"};
}  // namespace

std::vector<std::pair<std::string, std::string>> plot_images_in(const std::string& directory) {
  std::vector<std::pair<std::string, std::string>> images;
  std::error_code error;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    if (entry.path().extension() == ".png") files.push_back(entry.path());
  }
  auto rank = [](const fs::path& p) {
    const auto found = std::find(kFigureOrder.begin(), kFigureOrder.end(), p.stem().string());
    return std::make_pair(found - kFigureOrder.begin(), p.stem().string());
  };
  std::sort(files.begin(), files.end(), [&](const fs::path& a, const fs::path& b) { return rank(a) < rank(b); });
  for (const fs::path& file : files) {
    images.emplace_back(file.stem().string(), data_uri("image/png", read_binary_file(file.string())));
  }
  return images;
}

std::vector<std::pair<std::string, std::string>> plot_images(const Tape& tape, const std::string& title, int width,
                                                             int height) {
#if CARTPOLE_WITH_PLOTS
  const TemporaryDirectory directory("cartpole_report_plots_");
  RunPlotOptions options;
  options.width = width;
  options.height = height;
  options.formats = {PlotFormat::png};
  write_run_plots(tape, title, directory.path(), options);
  return plot_images_in(directory.path());
#else
  (void)tape;
  (void)title;
  (void)width;
  (void)height;
  throw Error("this cartpole was built without plots (CARTPOLE_WITH_PLOTS=OFF)");
#endif
}

void write_plots(HtmlWriter& html, const std::vector<std::pair<std::string, std::string>>& images) {
  html.open("div", {{"class", "plots"}});
  for (const auto& [name, uri] : images) {
    html.open("figure").empty("img", {{"src", uri}, {"alt", name}, {"class", "plot"}});
    html.element("figcaption", name).close();
  }
  html.close();
}

void write_video(HtmlWriter& html, const std::string& video_path, const std::string& page_directory,
                 size_t embed_limit) {
  const auto size = fs::file_size(video_path);
  char megabytes[32];
  std::snprintf(megabytes, sizeof megabytes, "%.2f MB", static_cast<double>(size) / (1024.0 * 1024.0));
  if (size < embed_limit) {
    html.open("video", {{"controls", ""}, {"preload", "metadata"}, {"class", "run-video"}})
        .empty("source", {{"src", data_uri("video/mp4", read_binary_file(video_path))}, {"type", "video/mp4"}})
        .text("This browser cannot play H.264 MP4 video.")
        .close();
    write_note(html, "Video embedded in this page (" + std::string(megabytes) + ").");
  } else {
    const std::string relative = fs::relative(fs::absolute(video_path), fs::absolute(page_directory)).generic_string();
    html.open("video", {{"controls", ""}, {"preload", "metadata"}, {"class", "run-video"}, {"src", relative}})
        .text("This browser cannot play H.264 MP4 video.")
        .close();
    html.open("p", {{"class", "note"}})
        .text("Video linked, not embedded (" + std::string(megabytes) + ", 5 MB or more): ")
        .element("a", relative, {{"href", relative}})
        .text(" — keep it beside this page.")
        .close();
  }
}

std::string json_scalar_text(const nlohmann::ordered_json& value) {
  if (value.is_null()) return "null";
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return value.dump();
  if (value.is_number()) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.6g", value.get<double>());
    return buffer;
  }
  return value.dump();
}

void write_json(HtmlWriter& html, const nlohmann::ordered_json& value) {
  if (value.is_object()) {
    if (value.empty()) {
      html.element("span", "(none)", {{"class", "muted"}});
      return;
    }
    html.open("table", {{"class", "kv"}});
    for (const auto& [key, item] : value.items()) {
      html.open("tr").element("th", key).open("td");
      write_json(html, item);
      html.close().close();
    }
    html.close();
  } else if (value.is_array()) {
    const bool scalars = std::all_of(value.begin(), value.end(), [](const auto& v) { return v.is_primitive(); });
    if (value.empty()) {
      html.element("span", "[]", {{"class", "muted"}});
    } else if (scalars && value.size() <= 6) {
      std::string text = "[";
      for (size_t i = 0; i < value.size(); ++i) text += (i ? ", " : "") + json_scalar_text(value[i]);
      html.text(text + "]");
    } else {
      html.open("ol", {{"start", "0"}});
      for (const auto& item : value) {
        html.open("li");
        write_json(html, item);
        html.close();
      }
      html.close();
    }
  } else {
    html.text(json_scalar_text(value));
  }
}

std::string video_provenance_text(long frames, int threads, const std::string& gl_renderer) {
  return std::to_string(frames) + " frames rendered on " + std::to_string(threads) +
         (threads == 1 ? " thread" : " threads") + " by the GL renderer " + gl_renderer + ".";
}

void write_note(HtmlWriter& html, const std::string& text) { html.element("p", text, {{"class", "note"}}); }

namespace {
constexpr const char* kStyle = R"css(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1150px; color: #222; padding: 0 1em; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
h3 { margin-bottom: 0.3em; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.55em; text-align: left; vertical-align: top; }
thead th { background: #f0f0f0; }
table.kv th { background: #f7f7f7; font-weight: normal; color: #444; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { color: #1a7f37; font-weight: bold; } .fail { color: #c62828; font-weight: bold; }
.note { color: #555; font-style: italic; } .muted { color: #888; }
code, pre { font-family: monospace; font-size: 0.9em; background: #f6f8fa; }
pre { padding: 0.6em; overflow-x: auto; border: 1px solid #e1e4e8; max-height: 40em; }
.charts { display: flex; flex-wrap: wrap; gap: 12px; }
.charts svg { border: 1px solid #e4e4e4; background: #fff; }
.plots { display: flex; flex-wrap: wrap; gap: 8px; }
.plots figure { margin: 0; } .plots img { width: 540px; border: 1px solid #e4e4e4; }
figcaption { font-size: 0.85em; color: #555; text-align: center; }
video.run-video { max-width: 100%; border: 1px solid #ccc; background: #000; }
.run-media { border: 1px solid #ddd; padding: 0.5em 1em; margin: 1em 0; border-radius: 4px; }
)css";
}  // namespace

void open_page(HtmlWriter& html, const std::string& title) {
  html.raw("<!DOCTYPE html>\n");
  html.open("html", {{"lang", "en"}}).open("head");
  html.empty("meta", {{"charset", "utf-8"}});
  html.empty("meta", {{"name", "viewport"}, {"content", "width=device-width, initial-scale=1"}});
  html.element("title", title);
  html.open("style").raw(kStyle).close();
  html.close();  // head
  html.open("body");
}

}  // namespace cartpole::report_detail
