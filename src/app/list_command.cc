#include "src/app/list_command.h"

#include <iostream>
#include <memory>
#include <sstream>

#include "cartpole/controllers/controller_registry.h"
#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"
#include "cartpole/metrics/metric_registry.h"
#include "cartpole/plant/engine_registry.h"
#include "cartpole/sim/disturbance_registry.h"
#include "src/campaign/distribution_registry.h"
#include "src/app/argument_checks.h"
#include "src/scenario/section_fields.h"

namespace cartpole {
namespace {

const std::vector<std::string> kKinds = {"controllers", "engines", "disturbances", "metrics", "distributions", "sections"};

// A markdown table cell: a '|' in the text would end the cell.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

// One extension with its fields, in either format.
void print_entry(std::ostream& out, const std::string& name, const std::string& description,
                 const std::string& extra, const std::vector<FieldInfo>& fields, bool markdown) {
  auto default_text = [](const FieldInfo& f) { return f.default_text ? *f.default_text : std::string("(required)"); };
  // The range is part of the meaning: most fields have none beyond their unit.
  auto meaning = [](const FieldInfo& f) { return f.range.empty() ? f.description : f.description + " (" + f.range + ")"; };
  if (markdown) {
    out << "**" << name << "**" << extra << ": " << description << "\n\n";
    if (fields.empty()) {
      out << "(no fields)\n\n";
      return;
    }
    out << "| field | unit | default | meaning |\n|---|---|---|---|\n";
    for (const FieldInfo& f : fields) {
      out << "| `" << f.name << "` | " << f.unit << " | " << cell(default_text(f)) << " | " << cell(meaning(f)) << " |\n";
    }
    out << "\n";
    return;
  }
  out << name << extra << ": " << description << "\n";
  for (const FieldInfo& f : fields) {
    out << "  " << f.name << (f.unit.empty() ? "" : " [" + f.unit + "]") << " = " << default_text(f) << "  "
        << meaning(f) << "\n";
  }
}

void list_kind(std::ostream& out, const std::string& kind, bool markdown) {
  if (markdown) out << "#### " << kind << "\n\n";
  if (kind == "controllers") {
    for (const ControllerType& t : controller_registry().entries()) {
      print_entry(out, t.name, t.description, "", t.fields, markdown);
    }
  } else if (kind == "engines") {
    for (const PlantEngine& e : engine_registry().entries()) print_entry(out, e.name, e.description, "", e.fields, markdown);
  } else if (kind == "disturbances") {
    for (const DisturbanceKind& d : disturbance_registry().entries()) {
      const std::string extra = " (" + d.unit + (d.scheduled ? ", scheduled" : ", at its time") + ")";
      print_entry(out, d.name, d.description, extra, d.fields, markdown);
    }
  } else if (kind == "distributions") {
    // A campaign axis names its distribution by its key, so the example shows how one is written.
    for (const Distribution& d : distribution_registry().entries()) {
      print_entry(out, d.name, d.description, markdown ? " (`" + d.example + "`)" : " (" + d.example + ")", d.fields,
                  markdown);
    }
  } else if (kind == "sections") {
    for (const SectionFields& section : scenario_section_fields()) {
      print_entry(out, section.key, section.description, "", section.fields, markdown);
    }
  } else {
    if (markdown) out << "| metric | unit | definition |\n|---|---|---|\n";
    for (const MetricDefinition& m : metric_registry().entries()) {
      if (markdown) {
        out << "| `" << m.name << "` | " << m.unit << " | " << cell(m.definition) << " |\n";
      } else {
        out << m.name << " [" << m.unit << "]: " << m.definition << "\n";
      }
    }
    if (markdown) out << "\n";
  }
}

}  // namespace

std::string registry_listing(const std::string& kind, bool markdown) {
  std::ostringstream out;
  if (kind == "all") {
    for (size_t i = 0; i < kKinds.size(); ++i) {
      if (i > 0 && !markdown) out << "\n";
      if (!markdown) out << "== " << kKinds[i] << "\n";
      list_kind(out, kKinds[i], markdown);
    }
    return out.str();
  }
  for (const std::string& k : kKinds) {
    if (k == kind) {
      list_kind(out, kind, markdown);
      return out.str();
    }
  }
  std::vector<std::string> choices = kKinds;
  choices.push_back("all");
  throw Error("list: unknown kind '" + kind + "'" + did_you_mean(kind, choices) +
              "; expected " + join(kKinds, ", ") + " or all");
}

void add_list_command(CLI::App& app) {
  struct Options {
    std::string kind = "all";
    std::string format = "text";
  };
  auto options = std::make_shared<Options>();
  CLI::App* list = app.add_subcommand(
      "list", "List the registered controllers, engines, disturbances, metrics, campaign distributions and the scenario sections' fields");
  list->add_option("kind", options->kind, join(kKinds, " | ") + " | all")
      ->capture_default_str();
  list->add_option("--format", options->format, "text or markdown")
      ->check(one_of({"text", "markdown"}))
      ->capture_default_str();
  list->callback([options] { std::cout << registry_listing(options->kind, options->format == "markdown"); });
}

}  // namespace cartpole
