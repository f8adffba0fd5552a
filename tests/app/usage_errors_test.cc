#include "src/app/usage_errors.h"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "src/app/argument_checks.h"

namespace cartpole {
namespace {

// The message for `arguments` parsed by a small tool shaped like cartpole's: `tool run FILE
// --out DIR [--count N] [--rate R] [--fast] [--set V]`.
std::string message_for(std::vector<std::string> arguments) {
  CLI::App app{"tool"};
  CLI::App* run = app.add_subcommand("run", "");
  std::string file, out, set;
  int count = 0;
  double rate = 0;
  bool fast = false;
  run->add_option("file", file, "")->required();
  run->add_option("--out", out, "")->required();
  run->add_option("--count", count, "")->check(whole_number_in(1, 10));
  run->add_option("--rate", rate, "");
  run->add_option("--set", set, "");
  run->add_flag("--fast", fast, "");
  app.require_subcommand(1);
  std::vector<const char*> argv = {"tool"};
  for (const std::string& a : arguments) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return usage_error_message(app, e);
  }
  return "(parsed)";
}

TEST(UsageErrors, ReadLikeEveryOtherErrorOfTheTool) {
  EXPECT_EQ(message_for({"run", "f", "--out", "d", "--count", "0"}), "--count: expected a whole number from 1 to 10, got '0'");
  EXPECT_EQ(message_for({"run", "f", "--out", "d", "--count", "many"}),
            "--count: expected a whole number from 1 to 10, got 'many'");
  EXPECT_EQ(message_for({"run", "f", "--out", "d", "--rate", "fast"}), "--rate: expected a number, got 'fast'");
  EXPECT_EQ(message_for({"run", "f", "--out", "d", "--fast=maybe"}), "--fast: expected no value (it is a flag), got 'maybe'");
  EXPECT_EQ(message_for({"run", "f", "--out", "d", "--set"}), "--set: expected a value, got none");
  EXPECT_EQ(message_for({"run", "f"}), "--out: required, not given (cartpole run --help)");
  EXPECT_EQ(message_for({"run", "--out", "d"}), "file: required, not given (cartpole run --help)");
  EXPECT_EQ(message_for({}), "expected a command, got none; the commands are run (cartpole --help)");
}

TEST(UsageErrors, NameTheFirstExtraArgumentAndTheClosestOption) {
  EXPECT_EQ(message_for({"run", "f", "--out", "d", "--fasst"}),
            "--fasst: not an option of 'cartpole run' (did you mean '--fast'?) (cartpole run --help)");
  EXPECT_EQ(message_for({"run", "f", "--out", "d", "--cuont=3"}),
            "--cuont: not an option of 'cartpole run' (did you mean '--count'?) (cartpole run --help)");
  EXPECT_EQ(message_for({"run", "f", "g", "h", "--out", "d"}),
            "'g': an extra argument, which 'cartpole run' does not take (cartpole run --help)");
}

}  // namespace
}  // namespace cartpole
