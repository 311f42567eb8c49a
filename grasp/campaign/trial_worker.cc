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
#include "grasp/trial/trial.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Larger than any frame or result; a length beyond it means the stream is not ours.
constexpr uint32_t kMaxMessageBytes = 256u << 20;
// Exit statuses of the worker besides 0 (a result was sent).
constexpr int kExitStorageFailed = 3;
constexpr int kExitOrphaned = 4;
constexpr int kExitBadArguments = 5;

// ------------------------------------------------------------------ messages (both ends)

void sendMessage(const json& message) {
  const std::vector<std::uint8_t> bytes = json::to_cbor(message);
  const uint32_t n = static_cast<uint32_t>(bytes.size());
  const std::uint8_t len[4] = {std::uint8_t(n), std::uint8_t(n >> 8), std::uint8_t(n >> 16), std::uint8_t(n >> 24)};
  std::string out(reinterpret_cast<const char*>(len), 4);
  out.append(bytes.begin(), bytes.end());
  for (size_t done = 0; done < out.size();) {
    const ssize_t k = ::write(STDOUT_FILENO, out.data() + done, out.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) std::_Exit(kExitOrphaned);  // the parent is gone; nobody wants the rest
    done += static_cast<size_t>(k);
  }
}

// The next message, or nothing at the end of the worker's output (or past the watchdog).
// An unreadable stream ends the reading too: the worker's exit then says what happened.
std::optional<json> receiveMessage(ChildProcess& child) {
  std::uint8_t len[4];
  if (!child.read(len, 4)) return std::nullopt;
  const uint32_t n = len[0] | (len[1] << 8) | (len[2] << 16) | (uint32_t(len[3]) << 24);
  if (n > kMaxMessageBytes) return std::nullopt;
  std::vector<std::uint8_t> bytes(n);
  if (!child.read(bytes.data(), n)) return std::nullopt;
  json m = json::from_cbor(bytes, true, false);
  if (!m.is_object()) return std::nullopt;
  return m;
}

// ------------------------------------------------------------------ the parent's side

std::string firstLine(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return line.empty() ? "" : ": " + line;
}

WorkerEnd classifyEnd(const ChildExit& exit, const std::optional<json>& result, const std::string& storage,
                      const std::string& stderr_text) {
  WorkerEnd end;
  if (!storage.empty()) return end.how = WorkerEnd::How::StorageFailed, end.message = storage, end;
  if (result) {
    end.how = WorkerEnd::How::Result;
    end.result = resultFromJson(*result, "the trial worker's result");
    return end;
  }
  if (exit.how == ChildExit::How::TimedOut) return end.how = WorkerEnd::How::TimedOut, end;
  end.how = WorkerEnd::How::Crashed;
  end.message = exit.how == ChildExit::How::Signaled ? "killed by " + signalName(exit.code)
                                                     : "exit status " + std::to_string(exit.code) + " without a result";
  end.message += firstLine(stderr_text);
  return end;
}

std::vector<std::string> workerArguments(const WorkerJob& job) {
  return {job.campaign_dir, job.trial_id, job.asset_dir, std::to_string(::getpid()), std::to_string(job.attempt),
          job.frames ? "1" : "0"};
}

// ------------------------------------------------------------------ the worker's side

// The object of trial `id`, as the manifest's list of planned trials names it.
std::string trialObject(const json& manifest, const std::string& id, const std::string& path) {
  for (const json& t : manifest.at("trials"))
    if (t.value("id", "") == id) return t.value("object", "");
  throw std::runtime_error(path + ": the campaign plans no trial '" + id + "'");
}

// The planned trial `id` of the campaign in dir/manifest.json, planned as the parent planned it:
// the campaign restricted to the trial's own object (a trial's plan depends only on its object,
// support, placement index, case, seed and engine; planning the others would read their meshes),
// with the database heights the parent computed.
PlannedTrial plannedTrial(const std::string& dir, const std::string& id, const std::string& asset_dir) {
  const std::string path = (fs::path(dir) / "manifest.json").string();
  std::ifstream in(path);
  const json manifest = json::parse(in);
  CampaignConfig config = campaignFromJson(manifest.at("campaign"), FieldPath(path, "campaign"));
  config.objects = {trialObject(manifest, id, path)};
  rememberManifestHeights(manifest, asset_dir, FieldPath(path));
  for (PlannedTrial& t : planTrials(config, asset_dir))
    if (t.id == id) return std::move(t);
  throw std::runtime_error(path + ": the campaign plans no trial '" + id + "'");
}

// The trial's result; an exception from the trial ends it as `invalid` (a refused config or
// object) or `crashed`. Storage failures pass through: they stop the campaign instead.
TrialResult runPlannedTrial(const PlannedTrial& t, const std::string& asset_dir, const std::string& dir,
                            bool send_frames) {
  TrialConfig config = t.config;
  if (send_frames)
    config.on_frame = [](const std::string&, const RecordedFrame& f) {
      json pads = json::array();
      for (const auto& pad : f.tactile) pads.push_back(pad.size());
      sendMessage({{"type", "frame"}, {"pads", pads}, {"frame", recordingFrameItem(f)}});
    };
  try {
    return runTrial(config, asset_dir, dir);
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

WorkerEnd runTrialInWorker(const WorkerJob& job, const std::function<void(const RecordedFrame&)>& on_frame) {
  // Huge pages for the worker's malloc (a GLIBC_TUNABLES the user set is kept).
  ChildProcess child(trialWorkerPath(), workerArguments(job), job.timeout, {kHugePageMallocEnvironment});
  std::optional<json> result;
  std::string storage;
  try {
    while (auto m = receiveMessage(child)) {
      const std::string type = m->value("type", "");
      if (type == "frame" && on_frame) {
        const auto pads = m->at("pads").get<std::vector<int>>();
        on_frame(frameFromRecordingItem(m->at("frame"), pads, "the trial worker's frame"));
      } else if (type == "result") {
        result = m->at("result");
      } else if (type == "storage_error") {
        storage = m->value("message", "a write failed");
      }
    }
  } catch (const std::exception&) {
    // Unreadable output: wait() closes the pipe, the worker dies of SIGPIPE at its next write
    // and counts as crashed (unless its result had already come).
  }
  const ChildExit exit = child.wait();
  return classifyEnd(exit, result, storage, child.errorOutput());
}

std::string trialWorkerPath() { return helperExecutablePath("graspsim_trial_worker", GRASPSIM_TRIAL_WORKER); }

int trialWorkerMain(int argc, char** argv) {
  if (argc != 7) {
    std::cerr << "graspsim_trial_worker runs one campaign trial for graspsim run; it is not meant to be started by hand\n";
    return kExitBadArguments;
  }
  const std::string dir = argv[1], id = argv[2], asset_dir = argv[3];
  // Dies with the campaign: a worker left running would write into a folder the next run clears.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (std::to_string(::getppid()) != argv[4]) return kExitOrphaned;
  applyTestHooks(id, std::atoi(argv[5]));
  try {
    const std::string trial_dir = (fs::path(dir) / "trials" / id).string();
    const TrialResult r = runPlannedTrial(plannedTrial(dir, id, asset_dir), asset_dir, trial_dir, argv[6] == std::string("1"));
    syncFilesIn(trial_dir);
    sendMessage({{"type", "result"}, {"result", resultToJson(r)}});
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
