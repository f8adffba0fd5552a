// ParameterList (text values read as a FieldSource) and the range checks every field table shares.
#include "cartpole/core/parameters.h"

#include <charconv>
#include <system_error>

#include "src/core/number_format.h"

namespace cartpole {
namespace {


std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

// A YAML 1.2 float as text: decimal or exponent form, or .inf / -.inf / .nan.
std::optional<double> parse_number(const std::string& text) {
  const std::string t = trimmed(text);
  if (t == ".inf" || t == "+.inf" || t == ".Inf" || t == ".INF") return std::numeric_limits<double>::infinity();
  if (t == "-.inf" || t == "-.Inf" || t == "-.INF") return -std::numeric_limits<double>::infinity();
  if (t == ".nan" || t == ".NaN" || t == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  const char* begin = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
  double v = 0.0;
  const auto [end, error] = std::from_chars(begin, t.data() + t.size(), v);
  if (t.empty() || error != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

}  // namespace

std::string domain_text(Domain domain) {
  switch (domain) {
    case Domain::positive: return "a positive number";
    case Domain::non_negative: return "a non-negative number";
    case Domain::any: break;
  }
  return "a number";
}

bool in_domain(double v, Domain domain) {
  if (std::isnan(v)) return false;
  switch (domain) {
    case Domain::positive: return v > 0.0;
    case Domain::non_negative: return v >= 0.0;
    case Domain::any: break;
  }
  return true;
}

std::string integer_text(long long min_value, long long max_value) {
  const bool has_min = min_value != std::numeric_limits<long long>::min();
  const bool has_max = max_value != std::numeric_limits<long long>::max();
  if (has_min && has_max) return "an integer from " + std::to_string(min_value) + " to " + std::to_string(max_value);
  if (has_min) return "an integer >= " + std::to_string(min_value);
  if (has_max) return "an integer <= " + std::to_string(max_value);
  return "an integer";
}

std::string format_field_number(double value) { return format_double(value); }

std::string FieldRange::text() const {
  if (low && high) return format_double(*low) + " to " + format_double(*high);
  std::string out;
  if (low) out = ">= " + format_double(*low);
  else if (high) out = "<= " + format_double(*high);
  else if (domain == Domain::positive) out = "> 0";
  else if (domain == Domain::non_negative) out = ">= 0";
  if (finite) out += out.empty() ? "finite" : ", finite";
  return out;
}

void check_in_range(const FieldSource& source, const std::string& key, double v, const FieldRange& range,
                    const std::string& unit) {
  if (range.finite && !std::isfinite(v)) {
    source.fail(key, "expected a finite number [" + unit + "], got '" + (v > 0 ? ".inf" : "-.inf") + "'");
  }
  if ((range.low && v < *range.low) || (range.high && v > *range.high)) {
    std::string expected = range.low && range.high ? format_double(*range.low) + " to " + format_double(*range.high)
                           : range.low             ? "at least " + format_double(*range.low)
                                                   : "at most " + format_double(*range.high);
    source.fail(key, "expected " + expected + " [" + unit + "]" + (range.why.empty() ? "" : " (" + range.why + ")") +
                         ", got " + format_double(v));
  }
}

const Parameter* ParameterList::find(const std::string& key) const {
  for (const Parameter& p : parameters_) {
    if (p.name == key) return &p;
  }
  return nullptr;
}

const Parameter* ParameterList::take(const std::string& key) {
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    if (parameters_[i].name == key) {
      read_[i] = true;
      return &parameters_[i];
    }
  }
  return nullptr;
}

SourceLocation ParameterList::location(const std::string& key) const {
  const Parameter* p = find(key);
  if (p != nullptr && (!p->location.key.empty() || !p->location.file.empty())) return p->location;
  return SourceLocation{"", 0, 0, path_.empty() ? key : path_ + "." + key, ""};
}

void ParameterList::fail(const std::string& key, const std::string& message, const std::string& hint) const {
  throw Error(location(key), message, hint);
}

double ParameterList::number(const std::string& key, std::optional<double> default_value, Domain domain,
                             const std::string& unit) {
  const std::string expected = domain_text(domain) + (unit.empty() ? "" : " [" + unit + "]");
  const Parameter* p = take(key);
  if (p == nullptr) {
    if (!default_value) fail(key, "required: expected " + expected + ", got nothing");
    return *default_value;
  }
  const std::optional<double> v = parse_number(p->text);
  if (!v || !in_domain(*v, domain)) fail(key, "expected " + expected + ", got '" + p->text + "'");
  return *v;
}

long long ParameterList::integer(const std::string& key, std::optional<long long> default_value, long long min_value,
                                 long long max_value) {
  const std::string expected = integer_text(min_value, max_value);
  const Parameter* p = take(key);
  if (p == nullptr) {
    if (!default_value) fail(key, "required: expected " + expected + ", got nothing");
    return *default_value;
  }
  const std::string t = trimmed(p->text);
  long long v = 0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || error != std::errc() || end != t.data() + t.size() || v < min_value || v > max_value) {
    fail(key, "expected " + expected + ", got '" + p->text + "'");
  }
  return v;
}

bool ParameterList::boolean(const std::string& key, std::optional<bool> default_value) {
  return choice(key, {"true", "false"}, default_value ? std::optional<std::string>(*default_value ? "true" : "false")
                                                      : std::nullopt) == "true";
}

std::string ParameterList::text(const std::string& key, std::optional<std::string> default_value) {
  const Parameter* p = take(key);
  if (p == nullptr) {
    if (!default_value) fail(key, "required: expected a value, got nothing");
    return *default_value;
  }
  return p->text;
}

std::string ParameterList::choice(const std::string& key, const std::vector<std::string>& choices,
                                  std::optional<std::string> default_value) {
  const std::string listed = join(choices, " | ");
  const Parameter* p = take(key);
  if (p == nullptr) {
    if (!default_value) fail(key, "required: expected one of " + listed + ", got nothing");
    return *default_value;
  }
  for (const std::string& c : choices) {
    if (c == p->text) return c;
  }
  fail(key, "expected one of " + listed + ", got '" + p->text + "'", did_you_mean_hint(p->text, choices));
}

Eigen::Vector3d ParameterList::vector3(const std::string& key, std::optional<Eigen::Vector3d> default_value,
                                       const std::string& unit) {
  const std::string expected = "3 numbers separated by ',' or blanks" + (unit.empty() ? "" : " [" + unit + "]");
  const Parameter* p = take(key);
  if (p == nullptr) {
    if (!default_value) fail(key, "required: expected " + expected + ", got nothing");
    return *default_value;
  }
  std::string text = p->text;
  for (char& c : text) {
    if (c == ',' || c == '[' || c == ']') c = ' ';
  }
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  int count = 0;
  std::size_t pos = 0;
  while ((pos = text.find_first_not_of(" \t", pos)) != std::string::npos) {
    const std::size_t end = text.find_first_of(" \t", pos);
    const std::optional<double> entry = parse_number(text.substr(pos, end - pos));
    if (!entry || !std::isfinite(*entry) || count == 3) fail(key, "expected " + expected + ", got '" + p->text + "'");
    v[count++] = *entry;
    pos = end;
  }
  if (count != 3) fail(key, "expected " + expected + ", got '" + p->text + "'");
  return v;
}

void ParameterList::finish(const std::vector<std::string>& known) const {
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    if (read_[i]) continue;
    const Parameter& p = parameters_[i];
    throw Error(location(p.name), "unknown field", did_you_mean_hint(p.name, known), "; known: " + join(known, ", "));
  }
}

}  // namespace cartpole
