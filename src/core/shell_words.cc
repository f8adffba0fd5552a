#include "src/core/shell_words.h"

#include <cstdio>

namespace cartpole {
namespace {

bool is_plain(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '@' ||
         c == '%' || c == '+' || c == '=' || c == ':' || c == ',' || c == '.' || c == '/' || c == '-';
}

bool is_control(char c) {
  const auto byte = static_cast<unsigned char>(c);
  return byte < 0x20 || byte == 0x7F;
}

// $'...': the only quoting whose text shows a control character as printable escapes.
std::string dollar_quoted(std::string_view word) {
  std::string q = "$'";
  for (const char c : word) {
    switch (c) {
      case '\n': q += "\\n"; break;
      case '\t': q += "\\t"; break;
      case '\r': q += "\\r"; break;
      case '\\': q += "\\\\"; break;
      case '\'': q += "\\'"; break;
      default:
        if (is_control(c)) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned>(static_cast<unsigned char>(c)));
          q += hex;
        } else {
          q += c;
        }
    }
  }
  return q + "'";
}

}  // namespace

std::string shell_quoted(std::string_view word) {
  if (word.empty()) return "''";
  bool plain = true;
  for (const char c : word) {
    if (is_control(c)) return dollar_quoted(word);
    plain = plain && is_plain(c);
  }
  if (plain) return std::string(word);
  std::string q = "'";
  for (const char c : word) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

std::string shell_command(const std::vector<std::string>& words) {
  std::string command;
  for (const std::string& word : words) {
    if (!command.empty()) command += ' ';
    command += shell_quoted(word);
  }
  return command;
}

std::optional<std::size_t> first_control_character(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (is_control(text[i])) return i;
  }
  return std::nullopt;
}

std::string control_character_name(char c) {
  switch (c) {
    case '\n': return "a newline";
    case '\t': return "a tab";
    case '\r': return "a carriage return";
    case '\0': return "a NUL byte";
    default: {
      char hex[16];
      std::snprintf(hex, sizeof hex, "byte 0x%02X", static_cast<unsigned>(static_cast<unsigned char>(c)));
      return hex;
    }
  }
}

std::string control_character_problem(std::string_view text) {
  const std::optional<std::size_t> at = first_control_character(text);
  if (!at) return "";
  return "holds " + control_character_name(text[*at]) + " at byte " + std::to_string(*at + 1) + " (" +
         shell_quoted(text) + ")";
}

}  // namespace cartpole
