// `cartpole list controllers|engines|disturbances|metrics|distributions|all [--format text|markdown]`: prints
// what the registries hold, every field with its unit and default. The text is generated from the
// same tables the scenario reader validates against; docs/reference.md and the README's tables
// are this command's markdown output, and a test keeps them equal.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace cartpole {

void add_list_command(CLI::App& app);

// The listing of one kind ("controllers", "engines", "disturbances", "metrics", "distributions") or
// "all".
// Throws cartpole::Error naming the kinds for anything else.
std::string registry_listing(const std::string& kind, bool markdown);

}  // namespace cartpole
