// `cartpole campaign-worker --parent PID`: the hidden mode in which `cartpole campaign --isolation
// process` starts its worker processes (src/campaign/worker_process.h). Not a user command: main()
// dispatches it before the command line is parsed, so it is in no help and no command list.
#pragma once

namespace cartpole {

inline constexpr const char* kCampaignWorkerCommand = "campaign-worker";

// The process's exit code.
int run_campaign_worker_command(int argc, char** argv);

}  // namespace cartpole
