// Campaign trials in worker processes (graspsim_trial_worker, grasp/campaign/trial_worker/main.cc),
// started with posix_spawn (core/io/child_process.h), so a trial that crashes (SIGSEGV, abort, out
// of memory) or hangs takes down only its worker, and engines with process-wide state (ODE's solve
// lock) run in parallel without sharing it. A worker runs one trial attempt after another, given
// on its stdin, so that its start (loading ~50 libraries, the manifest, the GL driver's and LLVM's
// one-time set-up, a warm heap: ~0.15 s a trial) is paid once per kTrialsPerWorkerProcess trials; a worker
// that crashed or was stopped is replaced by a fresh one for the next attempt, so a retry after a
// crash always starts clean. A trial's result does not depend on which worker ran it, nor on what
// that worker ran before (every trial builds its own world, and ODE's generator is seeded per step).
//
// The worker reads the campaign from DIR/manifest.json, and for each job plans the trial
// (planTrials), runs it into DIR/trials/<id>/, fsyncs that folder and answers. A job may name
// another campaign directory (a search's next evaluation in the same worker): the worker then reads
// that manifest. Both directions carry length-prefixed CBOR objects: jobs {"trial", "attempt",
// "frames", "campaign"} to the worker; messages
// {"type": "frame" | "result" | "storage_error", ...} back.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/io/child_process.h"
#include "core/sim/recording.h"
#include "grasp/results/trial_result.h"

namespace graspsim {

// Trials a worker process runs before it is replaced: a bound on whatever a process accumulates
// (its caches are bounded, but a leak in a library would not be).
inline constexpr int kTrialsPerWorkerProcess = 32;

struct WorkerJob {
  std::string trial_id;
  int attempt = 1;           // 1, or 2 for the retry after a crash
  double timeout = 0;        // [s] the watchdog: the worker is killed after this long without a result
  bool frames = false;       // send live frames (only when someone watches)
};

struct WorkerEnd {
  enum class How { Result, Crashed, TimedOut, StorageFailed };
  How how = How::Crashed;
  TrialResult result;   // How::Result
  std::string message;  // Crashed: "killed by SIGSEGV" or "exit status N", with its stderr's first line;
                        // StorageFailed: the worker's StorageError message
  bool reused_process = false;  // Crashed: in a process that had run trials before (its own state may
                                // be the cause: the campaign runs the attempt again in a fresh one)
};

// One campaign thread's worker: a process started on first use, kept for the next attempt after a
// result, replaced after a crash, a watchdog stop or kTrialsPerWorkerProcess trials.
//
// A worker dies with the thread that started it (PR_SET_PDEATHSIG follows the creating thread), so
// a TrialWorker is used on one thread for its whole life, as each campaign thread does.
class TrialWorker {
 public:
  // campaign_dir holds manifest.json; trials_per_process: after this many a fresh process
  // (tests set it low).
  TrialWorker(std::string campaign_dir, std::string asset_dir, int trials_per_process = kTrialsPerWorkerProcess);
  ~TrialWorker();  // ends the process (end of its stdin, then wait)
  TrialWorker(const TrialWorker&) = delete;
  TrialWorker& operator=(const TrialWorker&) = delete;

  // Runs one attempt of a trial, passing its live frames to `on_frame` (on this thread). The next
  // attempt after a crash, a watchdog stop or a trial ending in an exception gets a fresh process.
  // Never throws for anything the worker does; throws std::runtime_error when no worker can be
  // started (EMFILE, EAGAIN: a resource problem of this machine, not the trial's).
  WorkerEnd run(const WorkerJob& job, const std::function<void(const RecordedFrame&)>& on_frame);

  // Worker processes started so far (for tests: a healthy run starts one per
  // kTrialsPerWorkerProcess trials).
  int processesStarted() const { return started_; }

  // The campaign directory (holding manifest.json) of the jobs from now on. The running process
  // stays: it reads the other campaign's manifest at its next job.
  void useCampaign(std::string campaign_dir) { campaign_dir_ = std::move(campaign_dir); }

 private:
  void start();
  bool sendJob(const std::string& message);
  void retire();                                // ends the process (between trials: its stdin ends)
  WorkerEnd finish(const std::string& storage);  // reaps the process: how it ended

  std::string campaign_dir_, asset_dir_;
  int trials_per_process_;
  std::unique_ptr<ChildProcess> child_;
  int trials_in_process_ = 0;
  int started_ = 0;
  bool busy_ = false;  // a job is out
};

// Where runTrialInWorker finds graspsim_trial_worker: beside the running program, else where the
// build put it.
std::string trialWorkerPath();

// The worker's main (argv as TrialWorker passes it: CAMPAIGN_DIR ASSET_DIR PARENT_PID). Test-only hooks, read from the
// environment so tests can fail a chosen trial the way real faults do:
//   GRASPSIM_TEST_CRASH_TRIAL=<id>[@<attempt>]  the worker raises SIGSEGV (on that attempt only)
//   GRASPSIM_TEST_HANG_TRIAL=<id>               the worker hangs before the trial starts
int trialWorkerMain(int argc, char** argv);

}  // namespace graspsim
