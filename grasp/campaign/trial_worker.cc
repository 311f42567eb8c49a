#include "grasp/campaign/trial_worker.h"

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>
#include <sys/prctl.h>
#include <unistd.h>

#include "core/common/error.h"
#include "core/io/child_process.h"
#include "core/io/durable_files.h"
#include "core/sim/recording_items.h"
#include "grasp/campaign/campaign.h"
#include "grasp/campaign/campaign_heights.h"
#include "grasp/results/result_json.h"
#include "grasp/trial/shared_approach.h"
#include "grasp/trial/trial.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Larger than any frame or result; a length beyond it means the stream is not ours.
constexpr uint32_t kMaxMessageBytes = 256u << 20;
constexpr uint32_t kMaxJobBytes = 64u << 10;  // a job is a trial id and two numbers
// [s] for a healthy worker to exit once its stdin ends.
constexpr double kWorkerExitSeconds = 10;
// Exit statuses of the worker besides 0 (its stdin ended: no more trials).
constexpr int kExitStorageFailed = 3;
constexpr int kExitOrphaned = 4;
constexpr int kExitBadArguments = 5;

// ------------------------------------------------------------------ messages (both ends)

// A message as it goes over either direction: 4 bytes of length (little-endian), then CBOR.
std::string framed(const json& message) {
  const std::vector<std::uint8_t> bytes = json::to_cbor(message);
  const uint32_t n = static_cast<uint32_t>(bytes.size());
  const std::uint8_t len[4] = {std::uint8_t(n), std::uint8_t(n >> 8), std::uint8_t(n >> 16), std::uint8_t(n >> 24)};
  std::string out(reinterpret_cast<const char*>(len), 4);
  out.append(bytes.begin(), bytes.end());
  return out;
}

uint32_t frameLength(const std::uint8_t len[4]) { return len[0] | (len[1] << 8) | (len[2] << 16) | (uint32_t(len[3]) << 24); }

// The worker's side: a message to the campaign on stdout.
void sendMessage(const json& message) {
  const std::string out = framed(message);
  for (size_t done = 0; done < out.size();) {
    const ssize_t k = ::write(STDOUT_FILENO, out.data() + done, out.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) std::_Exit(kExitOrphaned);  // the parent is gone; nobody wants the rest
    done += static_cast<size_t>(k);
  }
}

// One framed CBOR object through `read` (exactly n bytes, or false), or nothing at the end of the
// stream or when what comes is no object, or longer than `max_bytes`.
template <class Read>
std::optional<json> readFramed(Read read, uint32_t max_bytes) {
  std::uint8_t len[4];
  if (!read(len, 4)) return std::nullopt;
  const uint32_t n = frameLength(len);
  if (n > max_bytes) return std::nullopt;
  std::vector<std::uint8_t> bytes(n);
  if (!read(bytes.data(), n)) return std::nullopt;
  json m = json::from_cbor(bytes, true, false);
  if (!m.is_object()) return std::nullopt;
  return m;
}

// The next message, or nothing at the end of the worker's output (or past the watchdog).
// An unreadable stream ends the reading too: the worker's exit then says what happened.
std::optional<json> receiveMessage(ChildProcess& child) {
  return readFramed([&](void* data, size_t n) { return child.read(data, n); }, kMaxMessageBytes);
}

// Reads exactly n bytes of stdin; false at its end.
bool readInput(void* data, size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = ::read(STDIN_FILENO, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

// The worker's side: the next job, or nothing once the campaign closed our stdin (or sent
// something that is no job: then there is nobody to answer either).
std::optional<json> receiveJob() {
  std::optional<json> job = readFramed(readInput, kMaxJobBytes);
  if (!job || !job->contains("trial") || !(*job)["trial"].is_string()) return std::nullopt;
  return job;
}

// ------------------------------------------------------------------ the parent's side

std::string firstLine(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return line.empty() ? "" : ": " + line;
}

// How a worker that sent no result ended: a storage failure it reported, the watchdog, or a crash.
WorkerEnd classifyEnd(const ChildExit& exit, const std::string& storage, const std::string& stderr_text) {
  WorkerEnd end;
  if (!storage.empty()) return end.how = WorkerEnd::How::StorageFailed, end.message = storage, end;
  if (exit.how == ChildExit::How::TimedOut) return end.how = WorkerEnd::How::TimedOut, end;
  end.how = WorkerEnd::How::Crashed;
  end.message = exit.how == ChildExit::How::Signaled ? "killed by " + signalName(exit.code)
                                                     : "exit status " + std::to_string(exit.code) + " without a result";
  end.message += firstLine(stderr_text);
  return end;
}


// ------------------------------------------------------------------ the worker's side

// The object of trial `id`, as the manifest's list of planned trials names it.
std::string trialObject(const json& manifest, const std::string& id, const std::string& path) {
  for (const json& t : manifest.at("trials"))
    if (t.value("id", "") == id) return t.value("object", "");
  throw std::runtime_error(path + ": the campaign plans no trial '" + id + "'");
}

// The campaign as a worker reads it once from dir/manifest.json (with the database heights the
// parent computed, put into this process's cache).
struct WorkerCampaign {
  std::string path;  // of manifest.json
  json manifest;
  CampaignConfig config;
};

WorkerCampaign readWorkerCampaign(const std::string& dir, const std::string& asset_dir) {
  WorkerCampaign c;
  c.path = (fs::path(dir) / "manifest.json").string();
  std::ifstream in(c.path);
  c.manifest = json::parse(in);
  c.config = campaignFromJson(c.manifest.at("campaign"), FieldPath(c.path, "campaign"));
  rememberManifestHeights(c.manifest, asset_dir, FieldPath(c.path));
  return c;
}

// The planned trial `id`, planned as the parent planned it: the campaign restricted to the trial's
// own object (a trial's plan depends only on its object, support, placement index, case, seed and
// engine; planning the others would read their meshes).
PlannedTrial plannedTrial(const WorkerCampaign& campaign, const std::string& id, const std::string& asset_dir) {
  CampaignConfig config = campaign.config;
  config.objects = {trialObject(campaign.manifest, id, campaign.path)};
  for (PlannedTrial& t : planTrials(config, asset_dir))
    if (t.id == id) return std::move(t);
  throw std::runtime_error(campaign.path + ": the campaign plans no trial '" + id + "'");
}

// The trial's result; an exception from the trial ends it as `invalid` (a refused config or
// object) or `crashed`. Storage failures pass through: they stop the campaign instead.
TrialResult runPlannedTrial(const PlannedTrial& t, const std::string& asset_dir, const std::string& dir,
                            bool send_frames, ApproachMemo& memo) {
  TrialConfig config = t.config;
  if (send_frames)
    config.on_frame = [](const std::string&, const RecordedFrame& f) {
      json pads = json::array();
      for (const auto& pad : f.tactile) pads.push_back(pad.size());
      sendMessage({{"type", "frame"}, {"pads", pads}, {"frame", recordingFrameItem(f)}});
    };
  try {
    return runTrial(config, asset_dir, dir, &memo);
  } catch (const StorageError&) {
    throw;
  } catch (const fs::filesystem_error& e) {
    throw StorageError(e.what());  // folders and copies the trial makes: the storage failed
  } catch (const std::exception& e) {
    config.applyCase();
    TrialResult r = resultIdentity(config);
    r.outcome = dynamic_cast<const InputError*>(&e) ? Outcome::Invalid : Outcome::Crashed;
    r.detail = e.what();
    return r;
  }
}

// The test-only faults (trial_worker.h).
void applyTestHooks(const std::string& id, int attempt) {
  if (const char* crash = std::getenv("GRASPSIM_TEST_CRASH_TRIAL")) {
    const std::string spec = crash;
    const auto at = spec.find('@');
    const bool this_attempt = at == std::string::npos || spec.substr(at + 1) == std::to_string(attempt);
    if (spec.substr(0, at) == id && this_attempt) std::raise(SIGSEGV);
  }
  if (const char* hang = std::getenv("GRASPSIM_TEST_HANG_TRIAL"); hang && id == hang)
    for (;;) ::pause();
}

}  // namespace

TrialWorker::TrialWorker(std::string campaign_dir, std::string asset_dir, int trials_per_process)
    : campaign_dir_(std::move(campaign_dir)), asset_dir_(std::move(asset_dir)), trials_per_process_(trials_per_process) {}

TrialWorker::~TrialWorker() {
  if (!child_) return;
  try {
    // Between trials it exits at the end of its stdin; in the middle of one (the run was left by
    // an exception) it is killed at once.
    if (busy_) child_->restartDeadline(0);
    retire();
  } catch (...) {
    // ChildProcess's destructor kills and reaps what is left.
  }
}

void TrialWorker::start() {
  // Huge pages for the worker's malloc (a GLIBC_TUNABLES the user set is kept); the deadline is
  // set per job.
  child_ = std::make_unique<ChildProcess>(trialWorkerPath(),
                                          std::vector<std::string>{campaign_dir_, asset_dir_, std::to_string(::getpid())},
                                          kWorkerExitSeconds, std::vector<std::string>{kHugePageMallocEnvironment}, true);
  trials_in_process_ = 0;
  ++started_;
}

WorkerEnd TrialWorker::finish(const std::string& storage) {
  const ChildExit exit = child_->wait();
  const std::string stderr_text = child_->errorOutput();
  child_.reset();
  return classifyEnd(exit, storage, stderr_text);
}

void TrialWorker::retire() {
  if (!busy_) child_->restartDeadline(kWorkerExitSeconds);
  finish("");  // its end of stdin makes a healthy worker exit
}

// The worker process for the next job: the one running, unless it has run its share of trials or
// ended since its last one (its stdin no longer takes the job); else a fresh one. False when even
// a fresh one does not take the job.
bool TrialWorker::sendJob(const std::string& message) {
  if (child_ && trials_in_process_ >= trials_per_process_) retire();
  if (child_ && !child_->write(message.data(), message.size())) {
    const WorkerEnd gone = finish("");
    std::cerr << "a campaign worker process ended between trials (" << gone.message << "); starting a fresh one\n";
  }
  if (child_) return true;
  start();
  return child_->write(message.data(), message.size());
}

WorkerEnd TrialWorker::run(const WorkerJob& job, const std::function<void(const RecordedFrame&)>& on_frame) {
  const std::string message =
      framed({{"trial", job.trial_id}, {"attempt", job.attempt}, {"frames", job.frames}, {"campaign", campaign_dir_}});
  if (!sendJob(message)) return finish("");
  const bool reused = trials_in_process_ > 0;
  busy_ = true;
  child_->restartDeadline(job.timeout);
  child_->clearErrorOutput();
  std::optional<json> result;
  std::string storage;
  bool unreadable = false;
  try {
    while (auto m = receiveMessage(*child_)) {
      const std::string type = m->value("type", "");
      if (type == "frame" && on_frame) {
        const auto pads = m->at("pads").get<std::vector<int>>();
        on_frame(frameFromRecordingItem(m->at("frame"), pads, "the trial worker's frame"));
      } else if (type == "result") {
        result = m->at("result");
        break;
      } else if (type == "storage_error") {
        storage = m->value("message", "a write failed");
        break;
      }
    }
  } catch (const std::exception&) {
    unreadable = true;
  }
  WorkerEnd end;
  if (result && storage.empty() && !unreadable) {
    try {
      end.result = resultFromJson(*result, "the trial worker's result");
      end.how = WorkerEnd::How::Result;
    } catch (const std::exception&) {
      unreadable = true;
    }
  }
  if (unreadable) {
    child_->restartDeadline(0);  // killed at once: nothing it says can be read
    finish("");
    busy_ = false;
    end.how = WorkerEnd::How::Crashed;
    end.message = "sent output that is not the worker protocol";
    return end;
  }
  if (end.how != WorkerEnd::How::Result) {
    end = finish(storage);
    busy_ = false;
    end.reused_process = end.how == WorkerEnd::How::Crashed && reused;
    return end;
  }
  busy_ = false;
  ++trials_in_process_;
  // A trial that ended in an exception (invalid, crashed) may have left an engine's process-wide
  // state anywhere: its process runs no other trial.
  if (end.result.outcome == Outcome::Crashed || end.result.outcome == Outcome::Invalid) retire();
  return end;
}

std::string trialWorkerPath() { return helperExecutablePath("graspsim_trial_worker", GRASPSIM_TRIAL_WORKER); }

int trialWorkerMain(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "graspsim_trial_worker runs campaign trials for graspsim run; it is not meant to be started by hand\n";
    return kExitBadArguments;
  }
  const std::string first_dir = argv[1], asset_dir = argv[2];
  // Dies with the campaign: a worker left running would write into a folder the next run clears.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (std::to_string(::getppid()) != argv[3]) return kExitOrphaned;
  try {
    std::string dir = first_dir;
    WorkerCampaign campaign = readWorkerCampaign(dir, asset_dir);
    // The campaign sends trials that share an approach one after another (campaign.cc); a search
    // sends its evaluations' trials, which plan alike, to the same worker.
    ApproachMemo memo;
    while (const std::optional<json> job = receiveJob()) {
      const std::string id = job->at("trial").get<std::string>();
      applyTestHooks(id, job->value("attempt", 1));
      if (const std::string next = job->value("campaign", dir); next != dir) {
        campaign = readWorkerCampaign(next, asset_dir);
        dir = next;
      }
      const std::string trial_dir = (fs::path(dir) / "trials" / id).string();
      const TrialResult r = runPlannedTrial(plannedTrial(campaign, id, asset_dir), asset_dir, trial_dir, job->value("frames", false), memo);
      syncFilesIn(trial_dir);
      sendMessage({{"type", "result"}, {"result", resultToJson(r)}});
    }
    return 0;
  } catch (const StorageError& e) {
    sendMessage({{"type", "storage_error"}, {"message", e.what()}});
    return kExitStorageFailed;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}

}  // namespace graspsim
