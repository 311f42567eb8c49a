// One writer per output directory: an exclusive flock(2) on DIR/.graspsim.lock, held for as long
// as the lock object lives. The kernel releases it however the process ends (SIGKILL included),
// so a dead run never leaves a stale lock; the file keeps the holder's pid, host and start time,
// which a second run names when it refuses.
#pragma once

#include <string>

namespace graspsim {

class DirectoryLock {
 public:
  // Takes the lock on `dir` (which must exist) without waiting. A directory held by another run
  // is an InputError naming that run: "DIR: in use by another graspsim run (pid P on host H,
  // started T)". Other failures (no permission, too many open files) are StorageErrors.
  explicit DirectoryLock(const std::string& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  static constexpr const char* kFileName = ".graspsim.lock";

 private:
  int fd_ = -1;
};

}  // namespace graspsim
