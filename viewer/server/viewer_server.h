// The embedded HTTP server of `graspsim serve` (docs/http-api.md): REST over a result directory,
// the browser viewer's static files, heatmap PNGs and the live SSE stream. Binds 127.0.0.1 unless
// told otherwise and serves only files it knows: the web root's files as listed at start-up, and
// each trial's known files looked up by trial id.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "viewer/server/live_channel.h"
#include "viewer/server/live_control.h"
#include "viewer/server/result_directory.h"

namespace graspsim::viewer {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (see ViewerServer::port())
  std::string web_root;  // the built viewer (web/dist); empty or missing: API only, / says so
  int max_stream_clients = 16;  // at most threads - 4, so that streams never take every worker
  int threads = 24;  // request workers (at least 4); each open SSE stream holds one
  // Connections and their requests (viewer/server/connection_front.h, docs/http-api.md).
  std::size_t max_connections = 128;
  std::size_t max_connections_per_client = 32;  // per remote address
  std::size_t max_queued_requests = 64;  // waiting for a worker; 503 beyond
  double head_timeout_s = 5;  // [s] for a whole request head; an idle kept-alive connection closes then too
  // Where a trial's scene.xml may include from besides the bundled assets: the asset directory
  // the trials ran with (the CLI passes its own, e.g. $GRASPSIM_ASSETS).
  std::vector<std::string> scene_dirs;
  // A live simulation to drive (`graspsim live`): POST /api/live/command, GET /api/live/scene and
  // /api/live/status; "/" is then the web root's live.html, the live control page.
  std::shared_ptr<LiveControl> control;
};

class ViewerServer {
 public:
  ViewerServer(ResultDirectory results, ServerOptions options, LiveChannel* live = nullptr);
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  // Binds (throws InputError naming host:port when it cannot) and serves on a background thread.
  void start();
  void stop();
  int port() const { return port_; }
  std::string url() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
};

}  // namespace graspsim::viewer
