#include "cartpole/core/error.h"

#include <utility>

namespace cartpole {
namespace {

void append_part(std::string& out, const std::string& part) {
  if (part.empty()) return;
  if (!out.empty()) out += ": ";
  out += part;
}

std::string after_location(const std::string& message, const std::string& hint, const std::string& after_hint) {
  return message + (hint.empty() ? std::string() : " (" + hint + ")") + after_hint;
}

std::string rendered(const SourceLocation& location, const std::string& body) {
  std::string out = location.text();
  append_part(out, body);
  return out;
}

}  // namespace

std::string SourceLocation::text() const {
  std::string out = file;
  // append(), not ":" + to_string(): GCC 12 warns falsely (-Wrestrict) on the temporary.
  if (line > 0) out.append(":").append(std::to_string(line));
  if (line > 0 && column > 0) out.append(":").append(std::to_string(column));
  append_part(out, via);
  append_part(out, key);
  return out;
}

Error::Error(SourceLocation location, std::string message, std::string hint, std::string after_hint)
    : std::runtime_error(rendered(location, after_location(message, hint, after_hint))),
      location_(std::move(location)),
      message_(std::move(message)),
      hint_(std::move(hint)),
      after_hint_(std::move(after_hint)) {}

Error Error::at(SourceLocation where) const {
  if (!location_) return Error(std::move(where), what());
  return Error(std::move(where), message_, hint_, after_hint_);
}

std::string Error::text_after_location() const {
  if (!location_) return what();
  return after_location(message_, hint_, after_hint_);
}

}  // namespace cartpole
