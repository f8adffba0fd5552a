#include "src/model/urdf_source_checks.h"

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "cartpole/core/error.h"
#include "cartpole/core/name_lists.h"

namespace cartpole {
namespace {

// The numeric attributes urdfdom reads, by element name: attribute -> number of components.
const std::map<std::string, std::map<std::string, size_t>>& numeric_attributes() {
  static const std::map<std::string, std::map<std::string, size_t>> table = {
      {"mass", {{"value", 1}}},
      {"inertia", {{"ixx", 1}, {"ixy", 1}, {"ixz", 1}, {"iyy", 1}, {"iyz", 1}, {"izz", 1}}},
      {"origin", {{"xyz", 3}, {"rpy", 3}}},
      {"axis", {{"xyz", 3}}},
      {"limit", {{"lower", 1}, {"upper", 1}, {"effort", 1}, {"velocity", 1}}},
      {"dynamics", {{"damping", 1}, {"friction", 1}}},
      {"box", {{"size", 3}}},
      {"cylinder", {{"radius", 1}, {"length", 1}}},
      {"sphere", {{"radius", 1}}},
      {"mesh", {{"scale", 3}}},
      {"color", {{"rgba", 4}}},
  };
  return table;
}

std::string last_path_component(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string describe(const SourceEntity& entity) { return entity.tag + " '" + entity.name + "'"; }

std::string names_or_none(const std::vector<std::string>& names) { return names.empty() ? "none" : join(names); }

void check_names(const UrdfSourceMap& source) {
  std::map<std::string, int> first_line;  // "tag name" -> line of its first definition
  for (const SourceEntity& entity : source.entities()) {
    if (entity.name.empty()) {
      throw Error(source.at(entity.line()), "<" + entity.tag +
                  "> needs a non-empty name attribute (found none)");
    }
    if (entity.tag == "material") continue;  // urdfdom allows repeating a material's name
    const auto [it, inserted] = first_line.emplace(entity.tag + " " + entity.name, entity.line());
    if (!inserted) {
      throw Error(source.at(entity.line(), describe(entity)),
                  "defined twice (first at line " + std::to_string(it->second) + ")");
    }
  }
}

void check_numbers(const UrdfSourceMap& source) {
  for (const SourceEntity& entity : source.entities()) {
    for (const SourceElement& element : entity.children) {
      const std::string element_name = last_path_component(element.path);
      const auto rule = numeric_attributes().find(element_name);
      if (rule == numeric_attributes().end()) continue;
      for (const auto& [attribute, count] : rule->second) {
        const std::string* text = element.attribute(attribute);
        if (text == nullptr || parse_finite_numbers(*text, count)) continue;
        const std::string expected =
            count == 1 ? "a finite number" : std::to_string(count) + " finite numbers";
        throw Error(source.at(element.line, describe(entity)), "<" + element.path + " " +
                    attribute + "> must be " + expected + " (got '" + *text + "')");
      }
    }
  }
}

void check_joints(const UrdfSourceMap& source) {
  std::vector<std::string> link_names;
  for (const SourceEntity& entity : source.entities()) {
    if (entity.tag == "link") link_names.push_back(entity.name);
  }
  const std::set<std::string> links(link_names.begin(), link_names.end());
  for (const SourceEntity& joint : source.entities()) {
    if (joint.tag != "joint") continue;
    const SourceLocation at = source.at(joint.line(), describe(joint));
    const std::string* type = joint.element.attribute("type");
    if (type == nullptr) {
      throw Error(at, "missing type attribute (expected fixed, prismatic, revolute or continuous)");
    }
    if (*type == "floating" || *type == "planar") {
      throw Error(at, "joint type '" + *type +
                  "' is not supported (expected fixed, prismatic, revolute or continuous)");
    }
    if (*type != "fixed" && *type != "prismatic" && *type != "revolute" && *type != "continuous") {
      throw Error(at, "unknown joint type '" + *type +
                  "' (expected fixed, prismatic, revolute or continuous)");
    }
    for (const std::string role : {"parent", "child"}) {
      const SourceElement* element = joint.find_child(role);
      const std::string* link = element ? element->attribute("link") : nullptr;
      if (link == nullptr) {
        throw Error(at, "missing <" + role + " link=\"...\"> (links: " + names_or_none(link_names) + ")");
      }
      if (links.count(*link) == 0) {
        throw Error(source.at(element->line, describe(joint)), role + " link '" + *link +
                    "' is not defined (links: " + names_or_none(link_names) + ")");
      }
    }
    // urdfdom would report this only as "two root links" (and leaks while doing so).
    const std::string& parent = *joint.find_child("parent")->attribute("link");
    if (parent == *joint.find_child("child")->attribute("link")) {
      throw Error(source.at(joint.find_child("child")->line, describe(joint)), "child link '" + parent +
                  "' is also its parent (a joint connects two different links)");
    }
    if (*type == "prismatic" || *type == "revolute") {
      const SourceElement* limit = joint.find_child("limit");
      const std::string unit = *type == "prismatic" ? "m" : "rad";
      const std::string hint = *type == "prismatic"
                                   ? "; for an unbounded rail use e.g. lower=\"-1e6\" upper=\"1e6\""
                                   : "; use a continuous joint for an unbounded angle";
      if (limit == nullptr) {
        throw Error(at, "a " + *type + " joint needs <limit lower upper effort velocity> (" +
                    unit + "), found no <limit>" + hint);
      }
      for (const std::string bound : {"lower", "upper"}) {
        if (limit->attribute(bound) == nullptr) {
          throw Error(source.at(limit->line, describe(joint)), "<limit> needs " + bound +
                      " (" + unit + "), found none" + hint);
        }
      }
    }
  }
}

}  // namespace

std::optional<std::vector<double>> parse_finite_numbers(const std::string& text, size_t count) {
  std::vector<double> values;
  std::istringstream tokens(text);
  std::string token;
  while (tokens >> token) {
    double value = 0.0;
    const char* begin = token.data() + (token[0] == '+' ? 1 : 0);  // from_chars refuses a '+'
    const char* end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
    values.push_back(value);
  }
  if (values.size() != count) return std::nullopt;
  return values;
}

void check_urdf_source(const UrdfSourceMap& source) {
  check_names(source);
  check_numbers(source);
  check_joints(source);
}

}  // namespace cartpole
