#include "viewer/server/connection_front.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include "viewer/server/request_policy.h"

namespace graspsim::viewer {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kReadChunk = 4096;      // [bytes] per recv
constexpr std::size_t kMaxDrained = 1 << 20;  // [bytes] read away from a closing connection at most
constexpr int kAcceptsPerWake = 64;

std::string addressOf(const sockaddr_storage& a) {
  char buf[INET6_ADDRSTRLEN] = "";
  if (a.ss_family == AF_INET) inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in&>(a).sin_addr, buf, sizeof buf);
  if (a.ss_family == AF_INET6) inet_ntop(AF_INET6, &reinterpret_cast<const sockaddr_in6&>(a).sin6_addr, buf, sizeof buf);
  return buf;
}

// Never blocks: refusals are a few hundred bytes on a connection whose send buffer is empty.
void sendNow(int fd, const std::string& bytes) { (void)::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL | MSG_DONTWAIT); }

bool wouldBlock() { return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR; }

Clock::duration toDuration(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

std::string secondsText(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

}  // namespace

ConnectionFront::ConnectionFront(int listen_fd, FrontLimits limits, Admit admit, Serve serve)
    : listen_fd_(listen_fd), limits_(limits), admit_(std::move(admit)), serve_(std::move(serve)) {
  if (::pipe2(wake_, O_NONBLOCK | O_CLOEXEC) != 0) throw std::runtime_error("cannot create the viewer server's wake-up pipe");
  ::fcntl(listen_fd_, F_SETFL, ::fcntl(listen_fd_, F_GETFL) | O_NONBLOCK);
  pool_ = std::make_unique<BoundedPool>(std::max(1, limits_.workers), limits_.max_queued);
}

ConnectionFront::~ConnectionFront() {
  pool_.reset();  // the workers finish what they serve
  for (const auto& entry : connections_) ::close(entry.first);
  ::close(wake_[0]);
  ::close(wake_[1]);
}

void ConnectionFront::stop() {
  stopping_ = true;
  const char byte = 0;
  (void)!::write(wake_[1], &byte, 1);
}

void ConnectionFront::run() {
  while (!stopping_) loopOnce();
  for (auto it = connections_.begin(); it != connections_.end();) {
    if (it->second.state == State::Busy) {
      // Its worker's next write fails at once: a client reading slowly cannot hold up the stop.
      ::shutdown(it->first, SHUT_RDWR);
      ++it;
      continue;
    }
    ::close(it->first);
    it = connections_.erase(it);
  }
  pool_.reset();   // joins the workers
  finishServed();  // stopping: closes what they served
  open_ = connections_.size();
}

void ConnectionFront::loopOnce() {
  std::vector<pollfd> fds{{wake_[0], POLLIN, 0}};
  const bool accepting = Clock::now() >= accept_paused_until_;
  if (accepting) fds.push_back({listen_fd_, POLLIN, 0});
  const std::size_t first_connection = fds.size();
  for (const auto& [fd, c] : connections_)
    if (c.state != State::Busy) fds.push_back({fd, POLLIN, 0});
  if (::poll(fds.data(), fds.size(), pollTimeoutMs()) < 0) return;  // EINTR: look again
  if (fds[0].revents) {
    char bytes[256];
    while (::read(wake_[0], bytes, sizeof bytes) > 0) {
    }
    finishServed();
  }
  for (std::size_t i = first_connection; i < fds.size(); ++i) {
    auto it = connections_.find(fds[i].fd);
    if (!fds[i].revents || it == connections_.end()) continue;
    if (it->second.state == State::Reading) readInput(it->second);
    else if (it->second.state == State::Draining) drain(it->second);
  }
  if (accepting && fds[1].revents) acceptNew();
  expire();
  open_ = connections_.size();
}

int ConnectionFront::pollTimeoutMs() const {
  const auto now = Clock::now();
  auto next = now + std::chrono::seconds(1);
  for (const auto& entry : connections_)
    if (entry.second.state != State::Busy) next = std::min(next, entry.second.deadline);
  if (accept_paused_until_ > now) next = std::min(next, accept_paused_until_);
  const long long ms = std::chrono::duration_cast<std::chrono::milliseconds>(next - now).count() + 1;
  return static_cast<int>(std::max(0LL, ms));
}

void ConnectionFront::acceptNew() {
  for (int i = 0; i < kAcceptsPerWake; ++i) {
    sockaddr_storage addr{};
    socklen_t len = sizeof addr;
    const int fd = ::accept4(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EINTR || errno == ECONNABORTED) continue;
      if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM)
        accept_paused_until_ = Clock::now() + std::chrono::milliseconds(100);  // else the poll spins
      return;
    }
    // Headers and body go out in separate writes: without TCP_NODELAY, Nagle's algorithm and the
    // client's delayed ACK hold every small answer back by ~40 ms.
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    const std::string client = addressOf(addr);
    if (!makeRoom(client)) {
      sendNow(fd, refusalAnswer({503, "too many connections; try again"}));
      ::shutdown(fd, SHUT_WR);
      char bytes[kReadChunk];
      (void)::recv(fd, bytes, sizeof bytes, MSG_DONTWAIT);  // a request already sent, so closing does not reset the answer
      ::close(fd);
      continue;
    }
    waitForHead(connections_.emplace(fd, Connection(fd, client, limits_.head)).first->second);
  }
}

int ConnectionFront::oldestWaiting(const std::string* client) const {
  int oldest = -1;
  for (const auto& [fd, c] : connections_) {
    if (c.state == State::Busy || (client && c.client != *client)) continue;
    if (c.state == State::Draining) return fd;
    if (oldest < 0 || c.waiting_since < connections_.at(oldest).waiting_since) oldest = fd;
  }
  return oldest;
}

bool ConnectionFront::makeRoom(const std::string& client) {
  const auto mine = static_cast<std::size_t>(
      std::count_if(connections_.begin(), connections_.end(), [&](const auto& e) { return e.second.client == client; }));
  if (mine >= limits_.max_per_client) {
    const int fd = oldestWaiting(&client);
    if (fd < 0) return false;
    drop(fd);
  }
  if (connections_.size() >= limits_.max_connections) {
    const int fd = oldestWaiting(nullptr);
    if (fd < 0) return false;
    drop(fd);
  }
  return true;
}

void ConnectionFront::waitForHead(Connection& c) {
  c.waiting_since = Clock::now();
  c.deadline = c.waiting_since + toDuration(limits_.head_timeout_s);
}

void ConnectionFront::readInput(Connection& c) {
  char bytes[kReadChunk];
  const ssize_t n = ::recv(c.fd, bytes, sizeof bytes, 0);
  if (n < 0 && wouldBlock()) return;
  if (n <= 0) return drop(c.fd);  // the client closed the connection, or it failed
  c.input.append(bytes, static_cast<std::size_t>(n));
  advance(c);
}

void ConnectionFront::advance(Connection& c) {
  if (c.admitted) return awaitBody(c);
  std::optional<HeadError> error;
  const std::size_t length = c.scanner.scan(c.input, error);
  if (error) return refuse(c, *error);
  if (length == 0) return;  // incomplete
  HeadError why;
  std::optional<RequestHead> head = parseHead(std::string_view(c.input).substr(0, length), why);
  if (!head) return refuse(c, why);
  if (auto refusal = admit_(*head)) return refuse(c, *refusal);
  c.input.erase(0, length);  // what follows is its body, then the next request (pipelined)
  c.scanner.reset();
  c.body_length = admittedBodyLength(*head);
  c.admitted = std::move(head);
  awaitBody(c);
}

// The admitted head's body, once all of it has arrived (within the request's deadline).
void ConnectionFront::awaitBody(Connection& c) {
  if (c.input.size() < c.body_length) return;
  std::string body = c.input.substr(0, c.body_length);
  c.input.erase(0, c.body_length);
  RequestHead head = std::move(*c.admitted);
  c.admitted.reset();
  dispatch(c, std::move(head), std::move(body));
}

void ConnectionFront::dispatch(Connection& c, RequestHead head, std::string body) {
  const bool last = c.served + 1 >= limits_.max_requests_per_connection;
  const int fd = c.fd;
  auto task = [this, fd, last, head = std::move(head), body = std::move(body)] {
    bool keep = false;
    try {
      keep = serve_(fd, head, body, last) && !last;
    } catch (...) {  // out of memory, say: this connection ends, the server goes on
    }
    {
      std::lock_guard<std::mutex> lock(done_mutex_);
      done_.emplace_back(fd, keep);
    }
    const char byte = 1;
    (void)!::write(wake_[1], &byte, 1);
  };
  if (!pool_->tryPush(std::move(task))) return refuse(c, {503, "the server is busy; try again"});
  c.state = State::Busy;
}

void ConnectionFront::refuse(Connection& c, const HeadError& why) {
  sendNow(c.fd, refusalAnswer(why));
  closeGracefully(c);
}

// No more requests: the client gets the end of the answer, and its unread input (a refused
// request's body, pipelined requests) is read away for a moment instead of being parsed, so that
// closing does not reset the connection before the client has read the answer.
void ConnectionFront::closeGracefully(Connection& c) {
  ::shutdown(c.fd, SHUT_WR);
  c.state = State::Draining;
  c.input = std::string();
  c.admitted.reset();
  c.deadline = Clock::now() + toDuration(limits_.linger_s);
}

void ConnectionFront::drain(Connection& c) {
  char bytes[4 * kReadChunk];
  const ssize_t n = ::recv(c.fd, bytes, sizeof bytes, 0);
  if (n < 0 && wouldBlock()) return;
  if (n <= 0 || (c.drained += static_cast<std::size_t>(n)) > kMaxDrained) drop(c.fd);
}

void ConnectionFront::finishServed() {
  std::vector<std::pair<int, bool>> done;
  {
    std::lock_guard<std::mutex> lock(done_mutex_);
    done.swap(done_);
  }
  for (const auto& [fd, keep] : done) {
    auto it = connections_.find(fd);
    if (it == connections_.end()) continue;
    Connection& c = it->second;
    ++c.served;
    if (stopping_) {
      drop(fd);
    } else if (!keep) {
      closeGracefully(c);
    } else {
      c.state = State::Reading;
      waitForHead(c);
      advance(c);  // a pipelined request may be here already
    }
  }
}

void ConnectionFront::expire() {
  const auto now = Clock::now();
  std::vector<int> due;
  for (const auto& [fd, c] : connections_)
    if (c.state != State::Busy && c.deadline <= now) due.push_back(fd);
  for (const int fd : due) {
    Connection& c = connections_.at(fd);
    if (c.state == State::Reading && (!c.input.empty() || c.admitted))
      refuse(c, {408, "the request did not arrive whole within " + secondsText(limits_.head_timeout_s)});
    else
      drop(fd);  // idle, or done draining
  }
}

void ConnectionFront::drop(int fd) {
  ::close(fd);
  connections_.erase(fd);
}

}  // namespace graspsim::viewer
