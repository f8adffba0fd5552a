#include "src/campaign/worker_process.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>

#include "src/campaign/run_verdict.h"
#include "cartpole/core/error.h"
#include "src/campaign/worker_protocol.h"

extern char** environ;

namespace cartpole {
namespace {

constexpr int kWorkerSocketFd = 3;  // the child's end of the socket (campaign_worker_command.cc)
constexpr int kPollMs = 50;         // how soon an interrupt is passed on
constexpr int kGraceSeconds = 5;    // for a worker to end after its socket's end

const std::string kWorker = "campaign worker process";

std::string errno_text(int error) { return std::strerror(error); }

// posix_spawn's attributes and file actions with their destroyers.
struct SpawnSetup {
  posix_spawnattr_t attributes;
  posix_spawn_file_actions_t actions;
  SpawnSetup() {
    posix_spawnattr_init(&attributes);
    posix_spawn_file_actions_init(&actions);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

}  // namespace

std::string process_end_text(int status) {
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    const char* abbreviation = sigabbrev_np(signal);
    const char* description = strsignal(signal);
    return std::string(abbreviation ? "SIG" + std::string(abbreviation) : "signal") + " (signal " +
           std::to_string(signal) + (description ? std::string(", ") + description : std::string()) + ")";
  }
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  return "wait status " + std::to_string(status);
}

WorkerProcessExecutor::WorkerProcessExecutor(const Campaign& campaign, const CampaignRunOptions& options)
    : campaign_(campaign), options_(options) {
  if (options.worker_executable.empty()) {
    throw Error("--isolation process: no cartpole executable to run the worker processes with (the library's "
                "CampaignRunOptions::worker_executable is empty)");
  }
}

WorkerProcessExecutor::~WorkerProcessExecutor() {
  if (pid_ > 0) {
    // Between runs (execute() returns only with a reply or a dead process): it ends at the
    // socket's end.
    if (socket_ >= 0) ::shutdown(socket_, SHUT_RDWR);
    finish_process();
  }
}

int WorkerProcessExecutor::finish_process() {
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
  // A worker ends at its socket's end at once; what has not ended after the grace (not a cartpole
  // worker, or one stuck in its controller) is killed, so that the campaign never hangs on it.
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kGraceSeconds);
  for (;;) {
    const pid_t ended = ::waitpid(pid_, &status, WNOHANG);
    if (ended == pid_ || (ended < 0 && errno != EINTR)) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid_, SIGKILL);
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      break;
    }
    ::usleep(2000);
  }
  pid_ = -1;
  return status;
}

void WorkerProcessExecutor::start() {
  int ends[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) {
    throw Error(kWorker + ": cannot make its socket: " + errno_text(errno));
  }
  // The child's end above the descriptors the file actions use: dup2 onto fd 3 then clears its
  // close-on-exec (a dup2 onto itself would not).
  const int child_end = ::fcntl(ends[1], F_DUPFD_CLOEXEC, 10);
  ::close(ends[1]);
  if (child_end < 0) {
    ::close(ends[0]);
    throw Error(kWorker + ": cannot make its socket: " + errno_text(errno));
  }
  SpawnSetup setup;
  posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&setup.actions, STDERR_FILENO, STDOUT_FILENO);  // nothing into the campaign's stdout
  posix_spawn_file_actions_adddup2(&setup.actions, child_end, kWorkerSocketFd);
  posix_spawn_file_actions_addclosefrom_np(&setup.actions, kWorkerSocketFd + 1);
  // Its own process group (the campaign passes one SIGINT on), default signal actions (python3,
  // when the library runs in it, ignores SIGPIPE and has its own SIGINT) and no blocked signal.
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (const int signal : {SIGINT, SIGTERM, SIGPIPE}) sigaddset(&defaults, signal);
  posix_spawnattr_setsigmask(&setup.attributes, &none);
  posix_spawnattr_setsigdefault(&setup.attributes, &defaults);
  posix_spawnattr_setpgroup(&setup.attributes, 0);
  posix_spawnattr_setflags(&setup.attributes,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const std::string parent = std::to_string(::getpid());
  std::vector<std::string> words = {"cartpole", "campaign-worker", "--parent", parent};
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = ::posix_spawn(&pid, options_.worker_executable.c_str(), &setup.actions, &setup.attributes,
                                    argv.data(), environ);
  ::close(child_end);
  if (spawned != 0) {
    ::close(ends[0]);
    throw Error(kWorker + ": cannot start " + options_.worker_executable + ": " + errno_text(spawned));
  }
  pid_ = pid;
  socket_ = ends[0];
  interrupt_passed_on_ = false;
  const std::string who = kWorker + " " + std::to_string(pid_);
  nlohmann::json overrides = nlohmann::json::array();
  for (const std::string& assignment : campaign_.base_overrides) overrides.push_back(assignment);
  std::optional<nlohmann::json> ready;
  try {
    // A socket closed or cut short here: the process ended, and how it ended says why.
    write_worker_message(socket_,
                         {{"file", std::filesystem::absolute(campaign_.file).string()},
                          {"set", overrides},
                          {"digest", campaign_.digest},
                          {"keep_telemetry", options_.keep == KeepTelemetry::all        ? "all"
                                             : options_.keep == KeepTelemetry::failures ? "failures"
                                                                                        : "none"}},
                         who);
    // Not passed on while it loads (its handler may not be there yet): the run request waits.
    ready = await_reply(false);
  } catch (const Error&) {
    ready.reset();
  }
  if (!ready) {
    const int status = finish_process();
    throw Error(who + " (" + options_.worker_executable + ") ended before it had loaded the campaign: " +
                process_end_text(status) + "; is it the cartpole executable of this build?");
  }
  if (ready->contains("error")) {
    finish_process();
    const nlohmann::json& error = (*ready)["error"];
    throw Error(error.is_string() ? error.get<std::string>() : who + ": an error without a message");
  }
  if (const auto flag = ready->find("ready"); flag == ready->end() || *flag != true) {
    finish_process();
    throw Error(who + ": its first message is not 'ready'");
  }
}

std::optional<nlohmann::json> WorkerProcessExecutor::await_reply(bool pass_interrupt_on) {
  for (;;) {
    if (pass_interrupt_on && options_.interrupt && options_.interrupt->load() && !interrupt_passed_on_) {
      ::kill(pid_, SIGINT);  // the run in flight ends as interrupted, as on a thread
      interrupt_passed_on_ = true;
    }
    pollfd readable{socket_, POLLIN, 0};
    const int ready = ::poll(&readable, 1, kPollMs);
    if (ready < 0 && errno != EINTR) throw Error(kWorker + ": cannot wait for its reply: " + errno_text(errno));
    if (ready > 0) return read_worker_message(socket_, kWorker + " " + std::to_string(pid_));
  }
}

RunRecord WorkerProcessExecutor::execute(const PlannedRun& plan, bool compare, const std::string& keep_directory) {
  if (pid_ < 0) {
    if (options_.interrupt && options_.interrupt->load()) {
      RunRecord record;  // not started: a rerun does it
      record.index = plan.index;
      record.status = "interrupted";
      return record;
    }
    start();
  }
  const std::string who = kWorker + " " + std::to_string(pid_);
  const auto begin = std::chrono::steady_clock::now();
  std::optional<nlohmann::json> reply;
  try {
    nlohmann::json request = {{"run", plan.index}, {"compare", compare}, {"keep_directory", keep_directory}};
    // A search probe's value follows from the outcomes before it, which only this side knows.
    if (const CampaignAxis* search = campaign_.search_axis()) {
      for (const auto& [key, value] : plan.values) {
        if (key == search->key) request["search_value"] = value;
      }
    }
    write_worker_message(socket_, request, who);
    reply = await_reply(true);
  } catch (const Error&) {
    // A socket the process left half-written or closed as it died: its death says why.
    reply.reset();
  }
  RunRecord record;
  if (!reply) {
    const int status = finish_process();
    record.index = plan.index;
    record.configuration = compare ? "compare" : "base";
    record.seed = plan.seed;
    record.values = plan.values;
    record.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (interrupt_passed_on_) {
      record.status = "interrupted";  // it died of the interrupt: not finished, a rerun does it
      return record;
    }
    record.status = kCrashedRunStatus;
    record.message = "controller crashed: " + process_end_text(status) + " (the " + kWorker +
                     " running this run died; the campaign went on in a new one)";
    record.passed = meets_pass_criteria(campaign_, record.status, record.metrics);
    return record;
  }
  if (reply->contains("error")) {
    const nlohmann::json& error = (*reply)["error"];
    throw Error(error.is_string() ? error.get<std::string>() : who + ": an error without a message");
  }
  record = run_record_from_json(*reply, who);
  const std::string expected_configuration = compare ? "compare" : "base";
  if (record.index != plan.index || record.configuration != expected_configuration) {
    throw Error(who + ": replied with run " + std::to_string(record.index) + " (" + record.configuration +
                ") to the request for run " + std::to_string(plan.index) + " (" + expected_configuration + ")");
  }
  const std::vector<std::string>& statuses = recorded_run_statuses();
  if (record.status != "interrupted" && std::find(statuses.begin(), statuses.end(), record.status) == statuses.end()) {
    throw Error(who + ": replied with the unknown status '" + record.status.substr(0, 40) + "'");
  }
  if (record.passed != meets_pass_criteria(campaign_, record.status, record.metrics)) {
    throw Error(who + ": replied with a verdict the campaign's criteria do not give for its status and metrics");
  }
  record.values = plan.values;
  return record;
}

}  // namespace cartpole
