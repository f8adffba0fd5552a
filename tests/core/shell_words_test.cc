#include "src/core/shell_words.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cartpole {
namespace {

TEST(ShellQuoted, LeavesPlainWordsAlone) {
  EXPECT_EQ(shell_quoted("/work/out/run_3"), "/work/out/run_3");
  EXPECT_EQ(shell_quoted("--dependency=afterok:17"), "--dependency=afterok:17");
  EXPECT_EQ(shell_quoted("shard_%a.log"), "shard_%a.log");
}

TEST(ShellQuoted, QuotesEverythingAShellWouldRead) {
  EXPECT_EQ(shell_quoted(""), "''");
  EXPECT_EQ(shell_quoted("my runs"), "'my runs'");
  EXPECT_EQ(shell_quoted("$(touch x)"), "'$(touch x)'");
  EXPECT_EQ(shell_quoted("`id`;ls"), "'`id`;ls'");
  EXPECT_EQ(shell_quoted("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quoted("~user"), "'~user'");
  EXPECT_EQ(shell_quoted("a*b"), "'a*b'");
}

TEST(ShellQuoted, WritesControlCharactersAsEscapes) {
  EXPECT_EQ(shell_quoted("a\nb"), "$'a\\nb'");
  EXPECT_EQ(shell_quoted("tab\there"), "$'tab\\there'");
  EXPECT_EQ(shell_quoted("esc\x1b[31m'q'\\"), "$'esc\\x1B[31m\\'q\\'\\\\'");
}

TEST(ShellCommand, JoinsQuotedWords) {
  EXPECT_EQ(shell_command({"cartpole", "run", "my scenario.yaml", "--out", "out"}),
            "cartpole run 'my scenario.yaml' --out out");
}

// The words come back intact from a real shell: bash reads the printed command line.
TEST(ShellCommand, BashReadsBackTheWordsItWasGiven) {
  const std::vector<std::string> words = {
      "printf", "%s\\0", "plain", "with space", "$(touch PWNED)", "`touch PWNED`", "a;b|c&d", "'single'", "\"double\"",
      "new\nline", "tab\t", "100% %j", "back\\slash", "", "*", "~", "#hash", "\x1b[0m", "caf\xC3\xA9"};
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("shell_words_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path script = dir / "script.sh";
  std::ofstream(script) << "cd " << shell_quoted(dir.string()) << "\n" << shell_command(words) << "\n";
  FILE* pipe = popen(("bash " + shell_quoted(script.string())).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 512> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  EXPECT_EQ(pclose(pipe), 0);
  std::string expected;
  for (size_t i = 2; i < words.size(); ++i) expected += words[i] + std::string(1, '\0');
  EXPECT_EQ(output, expected);
  EXPECT_FALSE(std::filesystem::exists(dir / "PWNED"));
  std::filesystem::remove_all(dir);
}

TEST(ControlCharacters, AreFoundAndNamed) {
  EXPECT_EQ(first_control_character("ordinary name, with spaces and caf\xC3\xA9"), std::nullopt);
  EXPECT_EQ(first_control_character("two\nlines"), 3u);
  EXPECT_EQ(first_control_character(std::string_view("nul\0", 4)), 3u);
  EXPECT_EQ(first_control_character("del\x7f"), 3u);
  EXPECT_EQ(control_character_name('\n'), "a newline");
  EXPECT_EQ(control_character_name('\x1b'), "byte 0x1B");
  EXPECT_EQ(control_character_problem("fine"), "");
  EXPECT_EQ(control_character_problem("abc\ndef"), "holds a newline at byte 4 ($'abc\\ndef')");
}

}  // namespace
}  // namespace cartpole
