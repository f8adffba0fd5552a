// A campaign worker process (--isolation process), seen from the campaign: a child of the cartpole
// executable in its hidden `campaign-worker` mode (src/campaign/campaign_worker.h), started with
// posix_spawn and an argument vector (never fork() of this multi-threaded process, never a
// shell), in a process group of its own (a terminal's Ctrl-C reaches the campaign, which passes
// one SIGINT on), connected by a Unix socket on its fd 3; its stdout goes to the campaign's
// stderr. It loads the campaign itself from the file and --set (and refuses another digest), then
// runs one run per request. When it dies during a run, that run is `crashed` with the signal and
// the next run starts a new process.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "src/campaign/run_executor.h"
#include "src/campaign/run_evaluation.h"

namespace cartpole {

class WorkerProcessExecutor : public RunExecutor {
 public:
  WorkerProcessExecutor(const Campaign& campaign, const CampaignRunOptions& options);
  ~WorkerProcessExecutor() override;  // ends the process (closing its socket) and waits for it
  WorkerProcessExecutor(const WorkerProcessExecutor&) = delete;
  WorkerProcessExecutor& operator=(const WorkerProcessExecutor&) = delete;

  RunRecord execute(const PlannedRun& plan, bool compare, const std::string& keep_directory) override;

 private:
  void start();           // spawns the process and waits for it to have loaded the campaign
  int finish_process();   // closes the socket, waits for the process; its wait status
  // Waits for the process's reply, passing one SIGINT on when the interrupt comes (if
  // `pass_interrupt_on`); nullopt when the process closed its socket (died).
  std::optional<nlohmann::json> await_reply(bool pass_interrupt_on);

  const Campaign& campaign_;
  const CampaignRunOptions& options_;
  pid_t pid_ = -1;
  int socket_ = -1;
  bool interrupt_passed_on_ = false;
};

// "SIGSEGV (signal 11, Segmentation fault)" for a wait status that ended by a signal, "exit
// status 4" for one that exited: what a crashed row's message says.
std::string process_end_text(int wait_status);

}  // namespace cartpole
