// What `cartpole identify` writes: DIR/identified.yaml, a model_overrides block of the
// identifiable fitted values (ready to paste into a scenario), with the fit's summary as comments;
// DIR/fit.json, every number of the fit; and the summary printed on stdout.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "src/identify/identification.h"

namespace cartpole::identify {

std::string identified_yaml(const IdentificationResult& result);
nlohmann::ordered_json fit_json(const IdentificationResult& result);
void print_summary(const IdentificationResult& result, std::ostream& out);

// Creates DIR (and its parents) and writes both files atomically. Throws cartpole::Error naming
// DIR when it is a file or cannot be created.
void write_identification(const IdentificationResult& result, const std::string& directory);

}  // namespace cartpole::identify
