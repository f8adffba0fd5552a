// Named parameters as a scenario writes them, and the one field-table mechanism every extension
// and scenario section reads its settings with: each field is stated once (name, unit, default,
// range, meaning) in a FieldTable, and the reader, the defaults, the validation messages,
// `cartpole list` and docs/reference.md all come from that statement. A table reads from a
// FieldSource: the scenario's YAML mapping (src/config/yaml_reader.h) or a ParameterList of text
// values (the command line, a program), so no extension needs the YAML library.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"

namespace cartpole {

// One `<section>.<name>: <value>` entry of a scenario, as text. Sequences arrive in the field
// tables' text form (rows ';', entries ','). `where` is "file:line: section.name" for messages,
// `location` the same place as data (the scenario reader sets both): an error about a field
// inside the value (a controller field) is restated at location.with_key(field key).
struct Parameter {
  std::string name;
  std::string text;
  std::string where;
  SourceLocation location = {};  // defaulted: {name, text, where} still initializes a Parameter
};

// A field of a registered extension.
struct FieldInfo {
  std::string name;
  std::string unit;                         // SI unit, "1" dimensionless, "" non-numeric
  std::optional<std::string> default_text;  // nullopt: required
  std::string description;
  std::string range = {};                   // "> 0", "0 to 6.283", "" for any value
};

// The parameter named `name`, or null.
inline const Parameter* find_parameter(const std::vector<Parameter>& parameters, const std::string& name) {
  for (const Parameter& p : parameters) {
    if (p.name == name) return &p;
  }
  return nullptr;
}



// Numeric domains a field may require.
enum class Domain { any, positive, non_negative };
// "a positive number", ...: what a message says is expected.
std::string domain_text(Domain domain);
bool in_domain(double v, Domain domain);  // NaN is in none
// "an integer from 1 to 10", "an integer >= 0": what a message says is expected (the type's
// limits stand for no bound).
std::string integer_text(long long min_value, long long max_value);

// Where a table's fields are read from. Each read names its key, so a bad value is refused at the
// place it was written: fail() throws cartpole::Error at location(key).
class FieldSource {
 public:
  virtual ~FieldSource() = default;
  virtual bool has(const std::string& key) const = 0;
  // A default of nullopt makes the key required.
  virtual double number(const std::string& key, std::optional<double> default_value, Domain domain = Domain::any,
                        const std::string& unit = "") = 0;
  virtual long long integer(const std::string& key, std::optional<long long> default_value,
                            long long min_value = std::numeric_limits<long long>::min(),
                            long long max_value = std::numeric_limits<long long>::max()) = 0;
  virtual bool boolean(const std::string& key, std::optional<bool> default_value) = 0;
  virtual std::string text(const std::string& key, std::optional<std::string> default_value) = 0;
  virtual std::string choice(const std::string& key, const std::vector<std::string>& choices,
                             std::optional<std::string> default_value) = 0;
  virtual Eigen::Vector3d vector3(const std::string& key, std::optional<Eigen::Vector3d> default_value,
                                  const std::string& unit = "") = 0;
  virtual SourceLocation location(const std::string& key) const = 0;
  // location(key).text(): "file:line: path.key".
  std::string where(const std::string& key) const { return location(key).text(); }
  [[noreturn]] virtual void fail(const std::string& key, const std::string& message,
                                 const std::string& hint = {}) const = 0;
};

// Text values by name (Parameter), read as a FieldSource: `cartpole check-model --integrator`, a
// program configuring an engine. Numbers parse as in YAML (".inf", "-.inf"); a vector is three
// numbers separated by ',' or blanks; every value must be read (finish()).
class ParameterList final : public FieldSource {
 public:
  explicit ParameterList(std::vector<Parameter> parameters, std::string path = {})
      : parameters_(std::move(parameters)), path_(std::move(path)), read_(parameters_.size(), false) {}
  bool has(const std::string& key) const override { return find(key) != nullptr; }
  double number(const std::string& key, std::optional<double> default_value, Domain domain = Domain::any,
                const std::string& unit = "") override;
  long long integer(const std::string& key, std::optional<long long> default_value,
                    long long min_value = std::numeric_limits<long long>::min(),
                    long long max_value = std::numeric_limits<long long>::max()) override;
  bool boolean(const std::string& key, std::optional<bool> default_value) override;
  std::string text(const std::string& key, std::optional<std::string> default_value) override;
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     std::optional<std::string> default_value) override;
  Eigen::Vector3d vector3(const std::string& key, std::optional<Eigen::Vector3d> default_value,
                          const std::string& unit = "") override;
  SourceLocation location(const std::string& key) const override;
  [[noreturn]] void fail(const std::string& key, const std::string& message, const std::string& hint = {}) const override;
  // Throws for the first parameter no read asked for, naming `known` in a "did you mean".
  void finish(const std::vector<std::string>& known) const;

 private:
  const Parameter* find(const std::string& key) const;
  const Parameter* take(const std::string& key);
  std::vector<Parameter> parameters_;
  std::string path_;  // "plant": keys are named "plant.<key>" where a parameter has no location
  std::vector<bool> read_;
};

// Bounds of a numeric field beyond its domain, with the reason (said in the message and listed).
struct FieldRange {
  Domain domain = Domain::any;
  bool finite = false;  // .inf refused (a domain admits it, where it means "unlimited")
  std::optional<double> low = {}, high = {};  // closed bounds
  std::string why = {};              // "the channel's full scale is 100 m"
  std::string text() const;          // "> 0", ">= 0", "0 to 100", "finite", ""
};

// One field of a table: what it is (FieldInfo) and how it is read into the target.
template <class Target>
struct FieldSpec {
  FieldInfo info;
  std::function<void(Target&, FieldSource&)> read;
};

template <class Target>
class FieldTable {
 public:
  explicit FieldTable(std::vector<FieldSpec<Target>> fields) : fields_(std::move(fields)) {}
  const std::vector<FieldSpec<Target>>& fields() const { return fields_; }
  std::vector<FieldInfo> infos() const {
    std::vector<FieldInfo> out;
    for (const FieldSpec<Target>& f : fields_) out.push_back(f.info);
    return out;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const FieldSpec<Target>& f : fields_) out.push_back(f.info.name);
    return out;
  }
  // Reads every field, in table order, into `target`; what the source lacks keeps target's value
  // (the default) unless the field is required.
  void read_into(FieldSource& source, Target& target) const {
    for (const FieldSpec<Target>& f : fields_) f.read(target, source);
  }
  Target read(FieldSource& source, Target defaults = {}) const {
    read_into(source, defaults);
    return defaults;
  }

 private:
  std::vector<FieldSpec<Target>> fields_;
};

// The number `v` read at `key` checked against `range`; throws through the source.
void check_in_range(const FieldSource& source, const std::string& key, double v, const FieldRange& range,
                    const std::string& unit);
std::string format_field_number(double value);

enum class Presence { optional, required };

// A number member. Its default is the target's value (stated in the table from `defaults`).
template <class Target>
FieldSpec<Target> number_field(std::string name, std::string unit, double Target::*member, std::string description,
                               FieldRange range = {}, Presence presence = Presence::optional,
                               const Target& defaults = Target{}) {
  FieldInfo info{name, unit, std::nullopt, std::move(description), range.text()};
  if (presence == Presence::optional) info.default_text = format_field_number(defaults.*member);
  return {std::move(info), [name, unit, member, range, presence](Target& t, FieldSource& source) {
            std::optional<double> fallback;
            if (presence == Presence::optional) fallback = t.*member;
            const double v = source.number(name, fallback, range.domain, unit);
            check_in_range(source, name, v, range, unit);
            t.*member = v;
          }};
}

// A member chosen from named values: `choices` pairs each spelling with its value.
template <class Target, class Value>
FieldSpec<Target> choice_field(std::string name, Value Target::*member,
                               std::vector<std::pair<std::string, Value>> choices, std::string description,
                               Presence presence = Presence::optional, const Target& defaults = Target{}) {
  std::vector<std::string> names;
  std::optional<std::string> default_name;
  for (const auto& [spelling, value] : choices) {
    names.push_back(spelling);
    if (!default_name && value == defaults.*member) default_name = spelling;
  }
  FieldInfo info{name, "", presence == Presence::optional ? default_name : std::nullopt, std::move(description),
                 join(names, " | ")};
  return {std::move(info), [name, member, choices, names, presence](Target& t, FieldSource& source) {
            std::optional<std::string> fallback;
            if (presence == Presence::optional) {
              for (const auto& [spelling, value] : choices) {
                if (value == t.*member) fallback = spelling;
              }
            }
            const std::string chosen = source.choice(name, names, fallback);
            for (const auto& [spelling, value] : choices) {
              if (spelling == chosen) t.*member = value;
            }
          }};
}

// A 3-vector member (finite entries).
template <class Target>
FieldSpec<Target> vector3_field(std::string name, std::string unit, Eigen::Vector3d Target::*member,
                                std::string description, Presence presence = Presence::optional,
                                const Target& defaults = Target{}) {
  std::optional<std::string> default_text;
  if (presence == Presence::optional) {
    const Eigen::Vector3d& d = defaults.*member;
    // Appended, not "literal" + string: GCC 12 warns falsely (-Wrestrict) on that at -O3.
    std::string text("[");
    text.append(format_field_number(d.x())).append(", ").append(format_field_number(d.y()));
    text.append(", ").append(format_field_number(d.z())).append("]");
    default_text = text;
  }
  return {FieldInfo{name, unit, default_text, std::move(description), ""},
          [name, unit, member, presence](Target& t, FieldSource& source) {
            std::optional<Eigen::Vector3d> fallback;
            if (presence == Presence::optional) fallback = t.*member;
            t.*member = source.vector3(name, fallback, unit);
          }};
}

// A text member (a name).
template <class Target>
FieldSpec<Target> text_field(std::string name, std::string Target::*member, std::string description,
                             Presence presence = Presence::optional, const Target& defaults = Target{}) {
  return {FieldInfo{name, "", presence == Presence::optional ? std::optional<std::string>(defaults.*member) : std::nullopt,
                    std::move(description), ""},
          [name, member, presence](Target& t, FieldSource& source) {
            std::optional<std::string> fallback;
            if (presence == Presence::optional) fallback = t.*member;
            t.*member = source.text(name, fallback);
          }};
}

}  // namespace cartpole
