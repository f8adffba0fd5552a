// The other end of a worker process (src/campaign/worker_process.h): `cartpole campaign-worker`
// reads the campaign's file, --set and digest, loads the campaign (refusing another digest: a file
// changed since the campaign began), then answers each run request with the run's record
// (evaluate_run, as a worker thread does), or with an error when the run cannot be done at all.
#pragma once

#include <atomic>

namespace cartpole {

// Serves requests on the socket `fd` until the campaign closes it; returns the exit code (0, or
// 1 after a message on stderr for a protocol fault).
int serve_campaign_runs(int fd, const std::atomic<bool>* interrupt);

}  // namespace cartpole
