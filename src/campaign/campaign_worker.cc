#include "src/campaign/campaign_worker.h"

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/campaign/campaign_runner.h"
#include "cartpole/core/error.h"
#include "src/campaign/worker_protocol.h"
#include "src/scenario/scenario.h"
#include "src/campaign/run_evaluation.h"

namespace cartpole {
namespace {

const std::string kCampaign = "the campaign (its worker's socket)";

std::string string_field(const nlohmann::json& message, const char* name) {
  const auto found = message.find(name);
  if (found == message.end() || !found->is_string()) {
    throw Error(kCampaign + ": its message has no text field '" + std::string(name) + "'");
  }
  return found->get<std::string>();
}

// The hello: the campaign as the campaign process loaded it, loaded here again.
Campaign load_announced_campaign(const nlohmann::json& hello, KeepTelemetry& keep) {
  std::vector<std::string> overrides;
  const auto set = hello.find("set");
  if (set == hello.end() || !set->is_array()) throw Error(kCampaign + ": its first message has no list 'set'");
  for (const nlohmann::json& assignment : *set) {
    if (!assignment.is_string()) throw Error(kCampaign + ": 'set' holds something other than text");
    overrides.push_back(assignment.get<std::string>());
  }
  keep = keep_telemetry_from_string(string_field(hello, "keep_telemetry"));
  Campaign campaign = load_campaign(string_field(hello, "file"), overrides);
  if (campaign.digest != string_field(hello, "digest")) {
    throw Error(campaign.file + ": the campaign or a file its runs read changed after the campaign began (another "
                "digest in its worker process); rerun the command to resume with the files as they are now");
  }
  return campaign;
}

}  // namespace

int serve_campaign_runs(int fd, const std::atomic<bool>* interrupt) {
  const std::string reply_to = kCampaign;
  try {
    const std::optional<nlohmann::json> hello = read_worker_message(fd, kCampaign);
    if (!hello) return 0;
    KeepTelemetry keep = KeepTelemetry::none;
    std::optional<Campaign> campaign;
    try {
      campaign = load_announced_campaign(*hello, keep);
    } catch (const Error& e) {
      write_worker_message(fd, {{"error", e.what()}}, reply_to);
      return 0;
    }
    write_worker_message(fd, {{"ready", true}}, reply_to);
    for (;;) {
      const std::optional<nlohmann::json> request = read_worker_message(fd, kCampaign);
      if (!request) return 0;  // the campaign is done with this worker
      const auto run = request->find("run");
      const auto compare = request->find("compare");
      if (run == request->end() || !run->is_number_integer() || compare == request->end() || !compare->is_boolean()) {
        throw Error(kCampaign + ": a request without a run index and compare flag");
      }
      nlohmann::json reply;
      try {
        const PlannedRun plan = plan_run(*campaign, run->get<long long>(),
                                         request->contains("search_value") ? string_field(*request, "search_value") : "");
        reply = run_record_json(evaluate_run(*campaign, plan, compare->get<bool>(), interrupt,
                                             string_field(*request, "keep_directory"), keep));
      } catch (const std::exception& e) {
        reply = {{"error", e.what()}};  // the campaign stops with it, as for a worker thread's
      }
      write_worker_message(fd, reply, reply_to);
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "cartpole campaign-worker: %s\n", e.what());
    return 1;
  }
}

}  // namespace cartpole
