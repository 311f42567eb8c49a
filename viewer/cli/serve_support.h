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
                                                  const std::string& trial_id = "");

}  // namespace graspsim::cli
