// What the serving subcommands share: `graspsim serve DIR`, and `--serve` on `run` and `trial`
// (the directory being written, with the running trial streamed live).
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "viewer/server/viewer_server.h"

namespace graspsim::cli {

struct ServeFlags {
  bool serve = false;
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string web;  // default: the built viewer (web/dist), GRASPSIM_WEB overrides
};

// --host, --port, --web; with `with_switch`, also the --serve flag that turns serving on.
void addServeOptions(CLI::App* cmd, ServeFlags& flags, bool with_switch);

// Ctrl+C / SIGTERM handling for serving commands. Constructed before any thread starts (the signals
// are blocked in every thread and taken by one watcher thread): until wait() is called a signal
// ends the process at once with exit code 130 (a campaign loses nothing: results are flushed per
// trial); wait() blocks until a signal arrives and then returns, so the server can stop cleanly.
class InterruptWatcher {
 public:
  InterruptWatcher();
  ~InterruptWatcher();
  void wait();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Starts a server over `dir` (a campaign or trial directory) and prints its address.
std::unique_ptr<viewer::ViewerServer> startViewer(const std::string& dir, const ServeFlags& flags, viewer::LiveChannel* live,
                                                  viewer::ResultDirectory::Layout layout = viewer::ResultDirectory::Layout::Detect,
                                                  const std::string& trial_id = "",
                                                  std::shared_ptr<viewer::LiveControl> control = nullptr);

// `--serve` on a command that writes results: the viewer over its output directory while it runs,
// the running trial streamed live, and serving on after the job until Ctrl+C.
class LiveSession {
 public:
  // Null unless flags.serve. Creates `dir` (the job writes into it) and starts the server.
  static std::unique_ptr<LiveSession> startIf(const ServeFlags& flags, const std::string& dir,
                                              viewer::ResultDirectory::Layout layout, const std::string& trial_id = "");
  viewer::LiveChannel& live() { return live_; }
  // Says the job is done and serves until Ctrl+C.
  void serveUntilInterrupted(const std::string& job);

 private:
  LiveSession() = default;
  InterruptWatcher interrupt_;  // first: the signals are blocked before the server's threads start
  viewer::LiveChannel live_;
  std::unique_ptr<viewer::ViewerServer> server_;
};

}  // namespace graspsim::cli
