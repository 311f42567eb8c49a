#include "viewer/server/routed_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace graspsim::viewer {

namespace {

using Clock = std::chrono::steady_clock;

void addressAndPort(const sockaddr_storage& a, std::string& ip, int& port) {
  char buf[INET6_ADDRSTRLEN] = "";
  if (a.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
    inet_ntop(AF_INET, &v4.sin_addr, buf, sizeof buf);
    port = ntohs(v4.sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
    inet_ntop(AF_INET6, &v6.sin6_addr, buf, sizeof buf);
    port = ntohs(v6.sin6_port);
  }
  ip = buf;
}

// What cpp-httplib reads and writes for one request: reads come from the head graspsim already
// read (then end of input: an admitted request has no body), writes go to the socket, each
// waiting at most `stall_s` for room and all within `total_s`.
class HeadStream : public httplib::Stream {
 public:
  HeadStream(int fd, const std::string& head, const WriteLimits& limits)
      : fd_(fd), head_(head), limits_(limits), start_(Clock::now()) {}

  bool is_readable() const override { return read_ < head_.size(); }
  bool is_writable() const override { return waitWritable(); }

  ssize_t read(char* ptr, size_t size) override {
    const size_t n = std::min(size, head_.size() - read_);
    std::memcpy(ptr, head_.data() + read_, n);
    read_ += n;
    return static_cast<ssize_t>(n);
  }

  ssize_t write(const char* ptr, size_t size) override {
    for (size_t sent = 0; sent < size;) {
      const ssize_t n = ::send(fd_, ptr + sent, size - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) {
        sent += static_cast<size_t>(n);
        continue;
      }
      if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return -1;
      if (!waitWritable()) return -1;
    }
    return static_cast<ssize_t>(size);
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override { name(::getpeername, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { name(::getsockname, ip, port); }
  socket_t socket() const override { return fd_; }
  bool readWholeHead() const { return read_ == head_.size(); }

 private:
  bool waitWritable() const {
    double wait_s = limits_.stall_s;
    if (limits_.total_s > 0)
      wait_s = std::min(wait_s, limits_.total_s - std::chrono::duration<double>(Clock::now() - start_).count());
    if (wait_s <= 0) return false;
    pollfd p{fd_, POLLOUT, 0};
    return ::poll(&p, 1, static_cast<int>(wait_s * 1000) + 1) == 1 && !(p.revents & (POLLERR | POLLHUP | POLLNVAL));
  }

  template <class F>
  void name(F f, std::string& ip, int& port) const {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    if (f(fd_, reinterpret_cast<sockaddr*>(&a), &len) == 0) addressAndPort(a, ip, port);
  }

  int fd_;
  const std::string& head_;
  WriteLimits limits_;
  Clock::time_point start_;
  size_t read_ = 0;
};

}  // namespace

int RoutedServer::bindListener(const std::string& host, int port) {
  const int bound = port == 0 ? bind_to_any_port(host) : (bind_to_port(host, port) ? port : -1);
  // cpp-httplib listens with a backlog of 5; connections beyond it wait in SYN retries (seconds)
  // before the front can even see them. On Linux a second listen() only resizes the backlog.
  if (bound > 0) ::listen(svr_sock_, 128);
  return bound;
}

void RoutedServer::closeListener() {
  const socket_t s = svr_sock_.exchange(INVALID_SOCKET);
  if (s == INVALID_SOCKET) return;
  ::shutdown(s, SHUT_RDWR);
  ::close(s);
}

bool RoutedServer::serve(int fd, const std::string& head, bool last, const WriteLimits& limits) {
  HeadStream stream(fd, head, limits);
  bool client_closes = false;
  const bool written = process_request(stream, last, client_closes, nullptr);
  // A head cpp-httplib did not read to its end was refused by it: whatever follows is not trusted.
  return written && !client_closes && !last && stream.readWholeHead();
}

}  // namespace graspsim::viewer
