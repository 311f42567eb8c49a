#include "core/io/directory_lock.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "core/common/error.h"
#include "core/common/storage_error.h"

namespace graspsim {

namespace {

// "pid 123 on host box, started 2026-12-16T17:03:00Z"
std::string holderLine() {
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  char when[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return "pid " + std::to_string(::getpid()) + " on host " + host + ", started " + when;
}

std::string readHolder(int fd) {
  char buf[512];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string text(buf, n > 0 ? static_cast<size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text.empty() ? "a run that has not yet written its name" : text;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / kFileName).string();
  // Close-on-exec: worker processes must not inherit (and so keep holding) the lock.
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw StorageError("cannot open lock file '" + path + "': " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = error == EWOULDBLOCK ? readHolder(fd_) : "";
    ::close(fd_);
    if (error != EWOULDBLOCK) throw StorageError("cannot lock '" + path + "': " + std::strerror(error));
    throw InputError(SourceLoc{dir, 0}, "in use by another graspsim run (" + holder +
                                            "); wait for it to end, or use another --out");
  }
  const std::string line = holderLine() + "\n";
  // Who holds it is for messages only; a failure to note it does not matter.
  const bool noted = ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, line.data(), line.size(), 0) == ssize_t(line.size());
  static_cast<void>(noted);
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace graspsim
