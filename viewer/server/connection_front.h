// The viewer server's own front door: it accepts connections and reads each request head itself,
// on one thread with non-blocking sockets, so that idle or trickling connections hold no worker
// and no more memory than a bounded head. Only a complete, checked head reaches a worker
// (BoundedPool), which routes it and writes the answer. cpp-httplib 0.11 would instead give every
// accepted connection a worker until its read timeout, and buffer any header line whole.
//
// Bounds: connections in all and per client address (the oldest one still waiting for its head
// makes room; when none is waiting, the new connection gets 503 and is closed), a queue of
// admitted requests (503 beyond), one deadline per request head and its body (408, or a quiet close
// when nothing was sent), requests per connection. Only an admitted head's declared body (a live
// command's, bounded by the policy) is read, and only then. A refused request's connection is closed after its
// answer: its unread input (a body, say) is drained for a moment and never parsed as a request.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "viewer/server/bounded_pool.h"
#include "viewer/server/request_head.h"

namespace graspsim::viewer {

struct FrontLimits {
  int workers = 24;                       // threads that serve admitted requests
  std::size_t max_queued = 64;            // admitted requests waiting for a worker; 503 beyond
  std::size_t max_connections = 128;      // open connections in all
  std::size_t max_per_client = 32;        // open connections from one remote address
  int max_requests_per_connection = 50;   // then the answer says Connection: close
  double head_timeout_s = 5;              // [s] for a whole request head, from accept or the previous answer
  double linger_s = 1;                    // [s] a refused connection's input is drained before it is closed
  HeadLimits head;
};

class ConnectionFront {
 public:
  // Decides on a parsed head, which it may rewrite; a refusal is answered and the connection closed.
  using Admit = std::function<std::optional<HeadError>(RequestHead&)>;
  // Serves one admitted request (its head and body) on the socket `fd` (on a worker thread,
  // bounding its own writes); true when the connection may carry another request. `last`: the
  // connection closes after it.
  using Serve = std::function<bool(int fd, const RequestHead& head, const std::string& body, bool last)>;

  // `listen_fd`: a listening socket; the front makes it non-blocking but does not close it.
  ConnectionFront(int listen_fd, FrontLimits limits, Admit admit, Serve serve);
  ~ConnectionFront();
  ConnectionFront(const ConnectionFront&) = delete;
  ConnectionFront& operator=(const ConnectionFront&) = delete;

  // Accepts and reads until stop(); then closes the idle connections, lets the workers finish the
  // requests they serve, and returns.
  void run();
  void stop();  // any thread, before or during run()
  std::size_t openConnections() const { return open_; }

 private:
  using Clock = std::chrono::steady_clock;
  enum class State { Reading, Busy, Draining };
  struct Connection {
    Connection(int socket, std::string address, HeadLimits head) : fd(socket), client(std::move(address)), scanner(head) {}
    int fd;
    std::string client;  // remote address
    std::string input;   // received and not yet served [bytes]; at most one head (or body) plus one read
    std::optional<RequestHead> admitted;  // a head admitted with a body still arriving (admittedBodyLength)
    std::size_t body_length = 0;          // [bytes] of that body
    HeadScanner scanner;
    State state = State::Reading;
    Clock::time_point waiting_since;  // for its current head: the oldest waiting one makes room
    Clock::time_point deadline;
    int served = 0;
    std::size_t drained = 0;  // [bytes] read away while Draining
  };

  void loopOnce();
  void acceptNew();
  bool makeRoom(const std::string& client);
  int oldestWaiting(const std::string* client) const;  // a Draining one first; -1: none
  void readInput(Connection& c);
  void advance(Connection& c);
  void awaitBody(Connection& c);
  void dispatch(Connection& c, RequestHead head, std::string body);
  void refuse(Connection& c, const HeadError& why);
  void closeGracefully(Connection& c);
  void drain(Connection& c);
  void finishServed();
  void expire();
  void waitForHead(Connection& c);
  void drop(int fd);
  int pollTimeoutMs() const;

  int listen_fd_;
  FrontLimits limits_;
  Admit admit_;
  Serve serve_;
  int wake_[2] = {-1, -1};  // a pipe: workers and stop() write a byte to wake the poll
  std::atomic<bool> stopping_{false};
  std::atomic<std::size_t> open_{0};
  std::map<int, Connection> connections_;  // by socket; touched by the front thread only
  Clock::time_point accept_paused_until_{};  // out of file descriptors: accepting waits a moment
  std::mutex done_mutex_;
  std::vector<std::pair<int, bool>> done_;  // served by a worker: socket, may carry another request
  std::unique_ptr<BoundedPool> pool_;       // last: destroyed (joined) first
};

}  // namespace graspsim::viewer
