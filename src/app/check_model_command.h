// `cartpole check-model FILE [--cart-joint NAME] [--pole-joint NAME] [--engine NAME]
// [--integrator rk4|semi_implicit] [--dt S]`: loads a URDF through the
// same loader the simulator uses and prints what the plants will see, so a model can be audited
// before it is simulated.
#pragma once

#include <CLI/CLI.hpp>
#include <ostream>

#include "cartpole/model/model_description.h"
#include "cartpole/plant/engine_registry.h"

namespace cartpole {

// Registers the check-model subcommand; its callback throws cartpole::Error on a bad model.
void add_check_model_command(CLI::App& app);

// The audit text: links (mass, COM, inertia in the link frame, principal moments), joints
// (type, parent/child, origin, axis, limits), the cart/pole assignment, the world-frame reduction,
// the conventions (upright offset, both signs against the cart's own direction), the joint
// dynamics and the actuator limit from <limit effort>, then the engine's own audit (for Bullet:
// its links and every engine default the plant overrides).
void print_model_audit(const ModelDescription& model, std::ostream& out, const PlantRecipe& engine,
                       const PlantSettings& settings);

}  // namespace cartpole
