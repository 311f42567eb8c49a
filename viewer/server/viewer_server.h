// The embedded HTTP server of `graspsim serve` (docs/http-api.md): REST over a result directory,
// the browser viewer's static files, heatmap PNGs and the live SSE stream. Binds 127.0.0.1 unless
// told otherwise and serves only files it knows: the web root's files as listed at start-up, and
// each trial's known files looked up by trial id.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "viewer/server/live_channel.h"
#include "viewer/server/result_directory.h"

namespace httplib {
class Server;
}

namespace graspsim::viewer {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (see ViewerServer::port())
  std::string web_root;  // the built viewer (web/dist); empty or missing: API only, / says so
  int max_stream_clients = 16;
  int threads = 24;  // request workers; each open SSE stream holds one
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
