#include "src/model/urdfdom_parse.h"

#include <console_bridge/console.h>
#include <mutex>
#include <urdf_parser/urdf_parser.h>

namespace cartpole {
namespace {

class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  explicit CapturingOutputHandler(UrdfdomParse& result) : result_(result) {}
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      result_.errors.push_back(text);
    } else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      result_.warnings.push_back(text);
    }
  }

 private:
  UrdfdomParse& result_;
};

// Installs the handler for its lifetime and restores the previous one (RAII). console_bridge's
// handler is process-global, hence the mutex for loads from several threads.
class ScopedOutputHandler {
 public:
  explicit ScopedOutputHandler(console_bridge::OutputHandler& handler)
      : lock_(mutex()),
        previous_handler_(console_bridge::getOutputHandler()),
        previous_level_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(&handler);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
  }
  ~ScopedOutputHandler() {
    // console_bridge keeps one "previous handler" slot, which restorePreviousOutputHandler()
    // would leave pointing at our soon-destroyed handler; installing the old one twice fills
    // both slots with it.
    console_bridge::useOutputHandler(previous_handler_);
    console_bridge::useOutputHandler(previous_handler_);
    console_bridge::setLogLevel(previous_level_);
  }
  ScopedOutputHandler(const ScopedOutputHandler&) = delete;
  ScopedOutputHandler& operator=(const ScopedOutputHandler&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  console_bridge::OutputHandler* previous_handler_;
  console_bridge::LogLevel previous_level_;
};

}  // namespace

UrdfdomParse parse_with_urdfdom(const std::string& xml_text) {
  UrdfdomParse result;
  CapturingOutputHandler handler(result);
  {
    ScopedOutputHandler scoped(handler);
    try {
      result.model = urdf::parseURDF(xml_text);
    } catch (const std::exception& e) {  // e.g. a malformed <robot version="...">
      result.model = nullptr;
      result.errors.push_back(e.what());
    }
  }
  return result;
}

}  // namespace cartpole
