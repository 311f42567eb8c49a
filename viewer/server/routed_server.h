// cpp-httplib's router and answer writer, run on one request head that graspsim has read and
// checked itself (connection_front.h): the head is handed over as bytes and the answer written to
// the connection's socket with time limits. cpp-httplib never reads from the socket here, so its
// unbounded header reading and its one-worker-per-connection accept loop are never used.
// Internal to viewer/server (it includes cpp-httplib).
#pragma once

#include <string>

// httplib pulls in <resolv.h>, whose `_res` macro clashes with Eigen's parameter names: include
// this header after every Eigen-using one.
#include <httplib.h>

namespace graspsim::viewer {

struct WriteLimits {
  double stall_s = 5;   // [s] a write that makes no progress for this long ends the connection
  double total_s = 30;  // [s] the whole answer; 0: unbounded (the live stream, bounded in number)
};

class RoutedServer : public httplib::Server {
 public:
  ~RoutedServer() override { closeListener(); }
  // Binds host:port (port 0: any free one) with cpp-httplib's address resolution; the port, or -1.
  int bindListener(const std::string& host, int port);
  int listener() const { return svr_sock_; }
  void closeListener();
  // Routes one complete head and writes the answer to `fd`; true when the connection may carry
  // another request (false after `last`, a `Connection: close`, or a failed write).
  bool serve(int fd, const std::string& head, bool last, const WriteLimits& limits);
};

}  // namespace graspsim::viewer
