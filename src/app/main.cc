// The cartpole command-line tool.
#include <CLI/CLI.hpp>
#include <iostream>

#include "src/core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"cartpole: physics-engine-in-the-loop cart-pole simulator"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
