#include "raw_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>

namespace graspsim::viewer::testing {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

sockaddr_in loopback(const std::string& ip, int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, ip.c_str(), &a.sin_addr);
  return a;
}

}  // namespace

RawConnection::RawConnection(int port, const std::string& source) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  timeval two_s{2, 0};
  ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &two_s, sizeof two_s);
  if (!source.empty()) {
    const sockaddr_in from = loopback(source, 0);
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&from), sizeof from) != 0) ::close(fd_), fd_ = -1;
  }
  const sockaddr_in to = loopback("127.0.0.1", port);
  if (fd_ >= 0 && ::connect(fd_, reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0) ::close(fd_), fd_ = -1;
}

RawConnection::~RawConnection() {
  if (fd_ >= 0) ::close(fd_);
}

bool RawConnection::send(const std::string& bytes) {
  for (size_t sent = 0; sent < bytes.size();) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<size_t>(n);
  }
  return true;
}

bool RawConnection::readable(double timeout_s) const {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, static_cast<int>(timeout_s * 1000)) == 1;
}

std::string RawConnection::readUntilClosed(double timeout_s, bool* closed) {
  std::string out;
  const auto start = Clock::now();
  if (closed) *closed = false;
  while (secondsSince(start) < timeout_s) {
    if (!readable(timeout_s - secondsSince(start))) break;
    char buf[65536];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) {
      if (closed) *closed = true;
      break;
    }
    out.append(buf, static_cast<size_t>(n));
  }
  return out;
}

std::string RawConnection::readAnswers(int count, double timeout_s) {
  std::string out;
  const auto start = Clock::now();
  auto complete = [&] {
    size_t pos = 0;
    for (int i = 0; i < count; ++i) {
      const size_t end = out.find("\r\n\r\n", pos);
      if (end == std::string::npos) return false;
      const std::string length = headerOf(out.substr(pos, end + 4 - pos), "Content-Length");
      pos = end + 4 + (length.empty() ? 0 : std::stoull(length));
      if (pos > out.size()) return false;
    }
    return true;
  };
  while (!complete() && secondsSince(start) < timeout_s && readable(timeout_s - secondsSince(start))) {
    char buf[65536];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) break;
    out.append(buf, static_cast<size_t>(n));
  }
  return out;
}

bool RawConnection::closedByServer(double timeout_s) const {
  if (!readable(timeout_s)) return false;
  char byte;
  const ssize_t n = ::recv(fd_, &byte, 1, MSG_PEEK | MSG_DONTWAIT);
  return n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK);
}

int statusOf(const std::string& bytes) {
  std::smatch m;
  return std::regex_search(bytes, m, std::regex(R"(^HTTP/1\.1 (\d{3}) )")) ? std::stoi(m[1]) : 0;
}

int answerCount(const std::string& bytes) {
  int n = 0;
  for (size_t pos = bytes.find("HTTP/1.1 "); pos != std::string::npos; pos = bytes.find("HTTP/1.1 ", pos + 1)) ++n;
  return n;
}

std::string headerOf(const std::string& bytes, const std::string& name) {
  const std::string head = bytes.substr(0, bytes.find("\r\n\r\n"));
  std::smatch m;
  return std::regex_search(head, m, std::regex("\r\n" + name + ": ([^\r]*)", std::regex::icase)) ? m[1].str() : "";
}

Memory memoryNow() {
  std::ifstream in("/proc/self/status");
  Memory m;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string key;
    double kib = 0;
    s >> key >> kib;
    if (key == "VmRSS:") m.rss_mib = kib / 1024;
    if (key == "VmHWM:") m.peak_mib = kib / 1024;
  }
  return m;
}

bool resetPeak() { return static_cast<bool>(std::ofstream("/proc/self/clear_refs") << "5" << std::flush); }

}  // namespace graspsim::viewer::testing
