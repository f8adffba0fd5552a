#include "src/campaign/worker_protocol.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

constexpr const char* kMagic = "CPW1 ";
// A record holds one message and a few dozen metrics: far below this. A larger length is a
// damaged frame, not a message to allocate for.
constexpr size_t kMaxMessageBytes = size_t{64} << 20;

// Reads exactly `size` bytes; false at end of file before the first one. Throws for an end in between.
bool read_exactly(int fd, char* data, size_t size, const std::string& from) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(from + ": cannot read its message: " + std::strerror(errno));
    if (n == 0) {
      if (done == 0) return false;
      throw Error(from + ": its message ends after " + std::to_string(done) + " of " + std::to_string(size) +
                  " bytes");
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

const nlohmann::json& field(const nlohmann::json& message, const char* name, nlohmann::json::value_t type,
                            const std::string& from) {
  const auto found = message.find(name);
  if (found == message.end()) throw Error(from + ": its message has no field '" + name + "'");
  const bool ok = found->type() == type ||
                  (type == nlohmann::json::value_t::number_integer && found->is_number_unsigned());
  if (!ok) throw Error(from + ": field '" + std::string(name) + "' is " + found->type_name() + ", not the expected type");
  return *found;
}

}  // namespace

std::string framed_worker_message(const nlohmann::json& message) {
  const std::string body = message.dump();
  return kMagic + std::to_string(body.size()) + "\n" + body;
}

void write_worker_message(int fd, const nlohmann::json& message, const std::string& to) {
  const std::string bytes = framed_worker_message(message);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(to + ": cannot send it a message: " + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
}

std::optional<nlohmann::json> read_worker_message(int fd, const std::string& from) {
  char magic[5];
  if (!read_exactly(fd, magic, sizeof magic, from)) return std::nullopt;
  if (std::memcmp(magic, kMagic, sizeof magic) != 0) throw Error(from + ": its message does not begin with 'CPW1 '");
  std::string length_text;
  for (;;) {
    char c = 0;
    if (!read_exactly(fd, &c, 1, from)) throw Error(from + ": its message ends in its length");
    if (c == '\n') break;
    if (c < '0' || c > '9' || length_text.size() >= 9) {
      throw Error(from + ": its message's length is not a number below 10^9");
    }
    length_text += c;
  }
  const std::string head = kMagic + length_text + "\n";
  std::string bytes = head;
  if (length_text.empty()) throw Error(from + ": its message has no length");
  const size_t length = std::stoul(length_text);
  if (length > kMaxMessageBytes) throw Error(from + ": its message claims " + length_text + " bytes (at most 64 MiB)");
  bytes.resize(head.size() + length);
  if (length > 0 && !read_exactly(fd, bytes.data() + head.size(), length, from)) {
    throw Error(from + ": its message ends after its length");
  }
  return parse_worker_message(bytes, from);
}

nlohmann::json parse_worker_message(const std::string& bytes, const std::string& from) {
  const size_t newline = bytes.find('\n');
  if (bytes.compare(0, 5, kMagic) != 0 || newline == std::string::npos) {
    throw Error(from + ": its message does not begin with 'CPW1 <length>'");
  }
  const std::string length_text = bytes.substr(5, newline - 5);
  if (length_text.empty() || length_text.size() > 9 || length_text.find_first_not_of("0123456789") != std::string::npos ||
      std::stoul(length_text) != bytes.size() - newline - 1) {
    throw Error(from + ": its message's length '" + length_text.substr(0, 20) + "' is not the " +
                std::to_string(bytes.size() - newline - 1) + " bytes that follow");
  }
  nlohmann::json message = nlohmann::json::parse(bytes.begin() + static_cast<std::ptrdiff_t>(newline) + 1, bytes.end(),
                                                 nullptr, false);
  if (message.is_discarded() || !message.is_object()) throw Error(from + ": its message is not a JSON object");
  return message;
}

std::string double_bits_text(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, bits);
  return text;
}

double double_from_bits_text(const std::string& text, const std::string& where) {
  if (text.size() != 16 || text.find_first_not_of("0123456789abcdef") != std::string::npos) {
    throw Error(where + ": expected the 16 hex digits of a double, got '" + text.substr(0, 40) + "'");
  }
  const std::uint64_t bits = std::stoull(text, nullptr, 16);
  double value = 0.0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

nlohmann::json run_record_json(const RunRecord& r) {
  nlohmann::json metrics = nlohmann::json::array();
  for (const auto& [name, value] : r.metrics) {
    metrics.push_back({name, value ? nlohmann::json(double_bits_text(*value)) : nlohmann::json(nullptr)});
  }
  return {{"index", r.index},       {"configuration", r.configuration},
          {"seed", r.seed},         {"status", r.status},
          {"passed", r.passed},     {"wall_time", double_bits_text(r.wall_time)},
          {"message", r.message},   {"metrics", metrics}};
}

RunRecord run_record_from_json(const nlohmann::json& m, const std::string& from) {
  using type = nlohmann::json::value_t;
  RunRecord r;
  r.index = field(m, "index", type::number_integer, from).get<long long>();
  r.configuration = field(m, "configuration", type::string, from).get<std::string>();
  const nlohmann::json& seed = field(m, "seed", type::number_integer, from);
  if (!seed.is_number_unsigned() && seed.get<long long>() < 0) throw Error(from + ": field 'seed' is negative");
  r.seed = seed.get<std::uint64_t>();
  r.status = field(m, "status", type::string, from).get<std::string>();
  r.passed = field(m, "passed", type::boolean, from).get<bool>();
  r.wall_time = double_from_bits_text(field(m, "wall_time", type::string, from).get<std::string>(), from + ": wall_time");
  r.message = field(m, "message", type::string, from).get<std::string>();
  for (const nlohmann::json& entry : field(m, "metrics", type::array, from)) {
    if (!entry.is_array() || entry.size() != 2 || !entry[0].is_string() || !(entry[1].is_string() || entry[1].is_null())) {
      throw Error(from + ": field 'metrics': expected [name, bits or null] pairs, got " + entry.dump().substr(0, 80));
    }
    const std::string name = entry[0].get<std::string>();
    r.metrics.emplace_back(name, entry[1].is_null() ? std::nullopt
                                                    : std::optional<double>(double_from_bits_text(
                                                          entry[1].get<std::string>(), from + ": metric " + name)));
  }
  return r;
}

}  // namespace cartpole
