// Campaign trials in worker processes (graspsim_trial_worker, grasp/campaign/trial_worker/main.cc):
// one process per trial attempt, started with posix_spawn (core/io/child_process.h), so a trial
// that crashes (SIGSEGV, abort, out of memory) or hangs takes down only its worker, and engines
// with process-wide state (ODE's solve lock) run in parallel without sharing it.
//
// The worker reads the campaign from DIR/manifest.json, plans its trials (planTrials) and runs the
// one it was given into DIR/trials/<id>/, fsyncs that folder, and sends typed messages on its
// stdout: length-prefixed CBOR objects {"type": "frame" | "result" | "storage_error", ...}.
#pragma once

#include <functional>
#include <string>

#include "core/sim/recording.h"
#include "grasp/results/trial_result.h"

namespace graspsim {

struct WorkerJob {
  std::string campaign_dir;  // holds manifest.json
  std::string trial_id;
  std::string asset_dir;
  int attempt = 1;           // 1, or 2 for the retry after a crash
  double timeout = 0;        // [s] the watchdog: the worker is killed after this long
  bool frames = false;       // send live frames (only when someone watches)
};

struct WorkerEnd {
  enum class How { Result, Crashed, TimedOut, StorageFailed };
  How how = How::Crashed;
  TrialResult result;   // How::Result
  std::string message;  // Crashed: "killed by SIGSEGV" or "exit status N", with its stderr's first line;
                        // StorageFailed: the worker's StorageError message
};

// Runs one attempt of a trial in a new worker process, passing its live frames to `on_frame`
// (on this thread). Never throws for anything the worker does; throws std::runtime_error when no
// worker can be started (EMFILE, EAGAIN: a resource problem of this machine, not the trial's).
WorkerEnd runTrialInWorker(const WorkerJob& job, const std::function<void(const RecordedFrame&)>& on_frame);

// Where runTrialInWorker finds graspsim_trial_worker: beside the running program, else where the
// build put it.
std::string trialWorkerPath();

// The worker's main (argv as runTrialInWorker passes it). Test-only hooks, read from the
// environment so tests can fail a chosen trial the way real faults do:
//   GRASPSIM_TEST_CRASH_TRIAL=<id>[@<attempt>]  the worker raises SIGSEGV (on that attempt only)
//   GRASPSIM_TEST_HANG_TRIAL=<id>               the worker hangs before the trial starts
int trialWorkerMain(int argc, char** argv);

}  // namespace graspsim
