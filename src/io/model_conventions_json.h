// What run.json states about the model that ran: how x and θ are defined for it (the upright
// offset and sign computed from the model) and the joint dynamics both plants simulated.
#pragma once

#include <nlohmann/json.hpp>

#include "cartpole/model/model_description.h"

namespace cartpole {

// Adds "model_conventions" and "joint_dynamics" to run_json.
void record_model_conventions(const ModelDescription& model, nlohmann::ordered_json& run_json);

}  // namespace cartpole
