// What both report pages embed: a run's paper-figure plots as PNG data URIs, its video (embedded
// or linked), JSON as tables, and a temporary directory for what is made on the way.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/core/tape.h"
#include "src/report/html.h"

namespace cartpole::report_detail {

// A fresh directory under the system's temporary directory, removed with everything in it.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const std::string& prefix);
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string read_binary_file(const std::string& path);  // throws cartpole::Error

// The figures of `tape` as (name, PNG data URI), rendered now at width x height. Throws
// cartpole::Error (also when the build has no plots).
std::vector<std::pair<std::string, std::string>> plot_images(const Tape& tape, const std::string& title, int width,
                                                             int height);

// The PNGs of an existing plots/ directory as (name, data URI), in the figures' order.
std::vector<std::pair<std::string, std::string>> plot_images_in(const std::string& directory);

// <div class="plots"> with one <figure> per image.
void write_plots(HtmlWriter& html, const std::vector<std::pair<std::string, std::string>>& images);

// A <video controls> of `video_path`: embedded as a data: URI when smaller than `embed_limit`
// bytes, else linked by its path relative to `page_directory`.
void write_video(HtmlWriter& html, const std::string& video_path, const std::string& page_directory,
                 size_t embed_limit);

// "N frames rendered on T threads by the GL renderer R.": which rasterizer drew a video.
std::string video_provenance_text(long frames, int threads, const std::string& gl_renderer);

// A JSON value as HTML: objects as two-column tables (nested), arrays of scalars inline, other
// arrays as lists.
void write_json(HtmlWriter& html, const nlohmann::ordered_json& value);

// <p class="note">.
void write_note(HtmlWriter& html, const std::string& text);

// The page's <head> (title, inline CSS) and the opening of <body>.
void open_page(HtmlWriter& html, const std::string& title);

// A scalar JSON value as text (numbers by %.6g, null as "null").
std::string json_scalar_text(const nlohmann::ordered_json& value);

inline constexpr size_t kEmbedVideoLimit = 5u * 1024u * 1024u;  // bytes

}  // namespace cartpole::report_detail
