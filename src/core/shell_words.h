// Text that a user wrote and that ends up in a shell: the batch scripts `campaign --slurm` writes,
// and every "reproduce this" command line printed in reports, summaries and messages. One quoting
// rule for all of them, so that a path holding `$(...)`, a backtick, `;` or a quote is one word,
// never a command.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cartpole {

// `word` as one shell word (POSIX sh and bash): unchanged when it holds only characters no shell
// treats specially (letters, digits, and _ @ % + = : , . / -), else in single quotes with each '
// written as '\''. A control character (a newline, a tab, ESC) cannot be read back from a
// printed line inside single quotes, so such a word is written $'...' with \n, \t or \xHH
// (POSIX.1-2024, bash, zsh, ksh). The empty word is ''.
std::string shell_quoted(std::string_view word);

// The words shell-quoted and joined by spaces: a command line that runs exactly `words`.
std::string shell_command(const std::vector<std::string>& words);

// Offset of the first control character (bytes 0x00-0x1F and 0x7F: newline, tab, carriage
// return, escape, ...) in `text`, or nullopt. Names and paths that reach a generated script or
// a printed command line are refused with it where they are read.
std::optional<std::size_t> first_control_character(std::string_view text);

// "a newline", "a tab", "a carriage return", "byte 0x1B", for messages.
std::string control_character_name(char c);

// "" when `text` holds no control character, else "holds a newline at byte 4 ($'abc\ndef')"
// — the text shell-quoted so that the message itself stays on one line.
std::string control_character_problem(std::string_view text);

}  // namespace cartpole
