#include "src/app/campaign_worker_command.h"

#include <sys/prctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <string>

#include "src/app/interruption.h"
#include "src/campaign/campaign_worker.h"

namespace cartpole {
namespace {

constexpr int kSocketFd = 3;  // worker_process.cc puts the socket there

int refuse(const char* why) {
  std::fprintf(stderr,
               "error: cartpole campaign-worker: %s; it is the worker process of `cartpole campaign --isolation "
               "process`, which starts it, not a command to run by hand\n",
               why);
  return 1;
}

}  // namespace

int run_campaign_worker_command(int argc, char** argv) {
  if (argc != 4 || std::string(argv[2]) != "--parent") return refuse("expected --parent PID");
  const std::string parent = argv[3];
  // Never outlives the campaign: killed when it ends, however it ends (the check after closes
  // the race with a campaign that ended before this line).
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (std::to_string(::getppid()) != parent) return refuse("its parent is not the process --parent names");
  struct stat socket_stat {};
  if (::fstat(kSocketFd, &socket_stat) != 0 || !S_ISSOCK(socket_stat.st_mode)) {
    return refuse("file descriptor 3 is not the campaign's socket");
  }
  return serve_campaign_runs(kSocketFd, &interruption_flag());
}

}  // namespace cartpole
