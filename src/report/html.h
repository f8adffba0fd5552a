// A small HTML writer for the self-contained report pages (include/cartpole/report/): text and
// attribute values are always escaped, elements are closed in order, and binary files become
// data: URIs so a page needs nothing beside itself.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cartpole {

// Escapes & < > " ' as character references: safe in element text and in quoted attribute values.
std::string html_escape(std::string_view text);

// RFC 4648 base64 with padding.
std::string base64_encode(std::string_view bytes);

// "data:<mime>;base64,<bytes>".
std::string data_uri(std::string_view mime, std::string_view bytes);

using HtmlAttributes = std::vector<std::pair<std::string, std::string>>;

class HtmlWriter {
 public:
  // <tag a="v" ...>; tag and attribute names are the program's own (never user text), values are
  // escaped. close() ends the innermost element still open.
  HtmlWriter& open(std::string_view tag, const HtmlAttributes& attributes = {});
  HtmlWriter& close();
  // A void element (<img>, <meta>, <br>): no content and no end tag.
  HtmlWriter& empty(std::string_view tag, const HtmlAttributes& attributes = {});
  // <tag ...>escaped text</tag>.
  HtmlWriter& element(std::string_view tag, std::string_view text, const HtmlAttributes& attributes = {});
  HtmlWriter& text(std::string_view text);  // escaped
  HtmlWriter& raw(std::string_view markup);  // the program's own markup (inline SVG), as is
  // The document so far with every element still open closed.
  std::string finish();
  size_t depth() const { return open_.size(); }

 private:
  void start_tag(std::string_view tag, const HtmlAttributes& attributes);
  std::string out_;
  std::vector<std::string> open_;
};

}  // namespace cartpole
