// The messages between a campaign and its worker processes (--isolation process): each one
// "CPW1 <length>\n" and that many bytes of JSON, over a Unix socket. A worker's reply is data from
// another process that may have been half-killed: every message is checked (frame, length bound,
// JSON, each field's type) before it is used, and a fault is a cartpole::Error naming it.
// Doubles travel as the 16 hex digits of their IEEE bits, so a row from a worker equals, bit for
// bit, the row the same run gives on a thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/campaign/campaign_database.h"

namespace cartpole {

// Writes one message to `fd` (EINTR retried; never SIGPIPE). Throws cartpole::Error naming `to`
// when the peer is gone.
void write_worker_message(int fd, const nlohmann::json& message, const std::string& to);
// Reads one message; nullopt when the peer closed the socket before its first byte (its end).
// Throws cartpole::Error naming `from` for a truncated or malformed one.
std::optional<nlohmann::json> read_worker_message(int fd, const std::string& from);

// The frame alone, for tests: "CPW1 <length>\n<json>", and its parse (throws cartpole::Error).
std::string framed_worker_message(const nlohmann::json& message);
nlohmann::json parse_worker_message(const std::string& bytes, const std::string& from);

std::string double_bits_text(double value);                                 // 16 hex digits
double double_from_bits_text(const std::string& text, const std::string& where);  // throws cartpole::Error

// A run's record as a worker sends it (its varied values are the plan's: not sent).
nlohmann::json run_record_json(const RunRecord& record);
// Checks every field's presence and type; `values` stays empty.
RunRecord run_record_from_json(const nlohmann::json& message, const std::string& from);

}  // namespace cartpole
