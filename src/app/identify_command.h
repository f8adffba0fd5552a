// `cartpole identify --model URDF --log FILE... [--fit KEY ...] [--fix KEY=VALUE ...] --out DIR
// [--segment S] [--max-delay-steps N] [--gravity G] [--horizon S]`: fits the model's mass
// properties, joint damping and friction (and optionally actuator gain, sensor angle offset, input
// delay) to recorded experiments (CSV logs or cartpole run directories), with the statistics that
// say what the data determine (docs/identification.md). Exit 1 with a message on bad input.
#pragma once

#include <CLI/CLI.hpp>

namespace cartpole {

void add_identify_command(CLI::App& app);

}  // namespace cartpole
