#include "core/io/child_process.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <map>
#include <mutex>
#include <poll.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace graspsim {

namespace {

constexpr size_t kKeptStderrBytes = 4096;

double steadyNow() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Both ends close on exec, so a child started meanwhile by another thread inherits neither;
// posix_spawn's dup2 onto the child's 1 and 2 clears the flag on those copies only.
void makePipe(int fds[2]) {
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
}

// environ plus those of `extra` whose name is not set yet.
std::vector<char*> environmentWith(const std::vector<std::string>& extra) {
  std::vector<char*> env;
  for (char** e = environ; *e; ++e) env.push_back(*e);
  for (const auto& kv : extra)
    if (!std::getenv(kv.substr(0, kv.find('=')).c_str())) env.push_back(const_cast<char*>(kv.c_str()));
  env.push_back(nullptr);
  return env;
}

}  // namespace

std::string signalName(int signal) {
  const char* abbrev = ::sigabbrev_np(signal);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signal);
}

ChildProcess::ChildProcess(const std::string& exe, const std::vector<std::string>& args, double timeout_seconds,
                           const std::vector<std::string>& extra_env, bool input)
    : deadline_(steadyNow() + timeout_seconds) {
  int out[2], err[2], in[2] = {-1, -1};
  makePipe(out);
  try {
    makePipe(err);
  } catch (...) {
    ::close(out[0]), ::close(out[1]);
    throw;
  }
  // A socket rather than a pipe for the child's stdin: send() with MSG_NOSIGNAL reports a child
  // that is gone as an error instead of killing this process with SIGPIPE.
  if (input && ::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in) != 0) {
    const int e = errno;
    ::close(out[0]), ::close(out[1]), ::close(err[0]), ::close(err[1]);
    throw std::runtime_error(std::string("socketpair: ") + std::strerror(e));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (input)
    posix_spawn_file_actions_adddup2(&actions, in[1], 0);
  else
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // Every signal at its default action and none blocked, whatever this process set: the child's
  // limits rely on SIGXCPU and SIGSEGV ending it.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> env = environmentWith(extra_env);
  const int rc = ::posix_spawn(&pid_, exe.c_str(), &actions, &attr, argv.data(), env.data());
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]), ::close(err[1]);
  if (input) ::close(in[1]);
  out_ = out[0], err_ = err[0], in_ = in[0];
  if (rc != 0) {
    closeFd(out_), closeFd(err_), closeFd(in_);
    reaped_ = true;
    throw std::runtime_error("cannot start '" + exe + "': " + std::strerror(rc));
  }
}

ChildProcess::~ChildProcess() {
  closeFd(out_), closeFd(err_), closeFd(in_);
  if (!reaped_) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

int ChildProcess::remainingMs() const {
  const double left = deadline_ - steadyNow();
  return left <= 0 ? 0 : static_cast<int>(left * 1000) + 1;
}

void ChildProcess::drainStderr() {
  char buf[4096];
  const ssize_t k = ::read(err_, buf, sizeof buf);
  if (k <= 0) {
    if (k == 0 || errno != EINTR) closeFd(err_);
    return;
  }
  if (stderr_.size() < kKeptStderrBytes)
    stderr_.append(buf, std::min(static_cast<size_t>(k), kKeptStderrBytes - stderr_.size()));
}

bool ChildProcess::waitForOutput() {
  pollfd fds[2] = {{out_, POLLIN, 0}, {err_, POLLIN, 0}};
  for (;;) {
    const int ms = remainingMs();
    if (ms == 0) return !(timed_out_ = true);
    const int n = ::poll(fds, 2, ms);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    if (fds[1].revents) drainStderr(), fds[1].fd = err_;
    if (fds[0].revents || (out_ < 0 && err_ < 0)) return true;
  }
}

bool ChildProcess::read(void* data, size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    if (out_ < 0 || !waitForOutput()) return false;
    const ssize_t k = ::read(out_, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      closeFd(out_);
      return false;
    }
    p += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

bool ChildProcess::write(const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    if (in_ < 0) return false;
    const ssize_t k = ::send(in_, p, n, MSG_NOSIGNAL);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

void ChildProcess::closeInput() { closeFd(in_); }

void ChildProcess::clearErrorOutput() {
  for (;;) {
    pollfd fd = {err_, POLLIN, 0};
    if (err_ < 0 || ::poll(&fd, 1, 0) <= 0 || !fd.revents) break;
    drainStderr();
  }
  stderr_.clear();
}

void ChildProcess::restartDeadline(double timeout_seconds) {
  deadline_ = steadyNow() + timeout_seconds;
  timed_out_ = false;
}

ChildExit ChildProcess::wait() {
  closeFd(out_);  // anything more it writes is unwanted
  closeFd(in_);   // and it has nothing more to read
  while (err_ >= 0 && waitForOutput()) {
  }
  int status = 0;
  for (;;) {
    if (timed_out_) ::kill(pid_, SIGKILL);
    const pid_t r = ::waitpid(pid_, &status, timed_out_ ? 0 : WNOHANG);
    if (r == pid_) break;
    if (r < 0 && errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    if (r == 0 && remainingMs() == 0) timed_out_ = true;
    else if (r == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  reaped_ = true;
  if (timed_out_) return {ChildExit::How::TimedOut, 0};
  if (WIFSIGNALED(status)) return {ChildExit::How::Signaled, WTERMSIG(status)};
  return {ChildExit::How::Exited, WEXITSTATUS(status)};
}

std::string helperExecutablePath(const std::string& name, const std::string& built_path) {
  static std::mutex mutex;
  static std::map<std::string, std::string> resolved;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = resolved.find(name);
  if (it != resolved.end()) return it->second;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path beside = self.parent_path() / name;
  if (!ec && std::filesystem::is_regular_file(beside, ec)) return resolved.emplace(name, beside.string()).first->second;
  if (const char* dir = std::getenv("GRASPSIM_BIN_DIR"); dir && *dir) {
    const std::filesystem::path in_dir = std::filesystem::path(dir) / name;
    if (std::filesystem::is_regular_file(in_dir, ec)) return resolved.emplace(name, in_dir.string()).first->second;
  }
  return resolved.emplace(name, built_path).first->second;
}

}  // namespace graspsim
