// A helper program run as a process of its own, so that whatever it does (crash, run out of
// memory, hang) cannot take graspsim down. Started with posix_spawn, which is safe in a
// multithreaded process (fork without exec is not: the child may only call async-signal-safe
// functions, and a lock held by another thread at the fork stays locked in it forever). Its
// stdout is read through a pipe against a wall-clock deadline; its stderr is kept (the first few
// KB) for messages.
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace graspsim {

struct ChildExit {
  enum class How { Exited, Signaled, TimedOut };
  How how = How::Exited;
  int code = 0;  // Exited: the exit status; Signaled: the signal number
};

// "SIGSEGV" for SIGSEGV, "signal 77" for a number without a name.
std::string signalName(int signal);

// The path of one of graspsim's helper executables (e.g. "graspsim_mesh_import"): the one beside
// the running executable when there is one (an installed or copied bin/), else the one in
// $GRASPSIM_BIN_DIR when set (programs that are not in bin/: the Python module, projects built on
// the installed package), else `built_path`, where the build put it. Resolved once per name.
std::string helperExecutablePath(const std::string& name, const std::string& built_path);

// For a helper's `extra_env`: glibc's malloc asks for transparent huge pages on the memory it
// maps (glibc >= 2.35; older ones ignore the name). A helper is a fresh process that touches its
// memory once, so 2 MB pages save most of its page faults: the mesh importer's 16 MiB assimp
// buffer (~4000 faults, ~60 -> ~15 ms per file), a trial worker's ~200 MB (~45000 -> ~18000
// faults; docs/performance.md, "Report and perception cost"). Pixels and results are unchanged.
inline constexpr const char* kHugePageMallocEnvironment = "GLIBC_TUNABLES=glibc.malloc.hugetlb=1";

class ChildProcess {
 public:
  // Starts `exe` with `args` as argv[1..], stdin from /dev/null (or, with `input`, from a socket
  // that write() feeds), this process's environment plus `extra_env` ("NAME=value"; a NAME already
  // set keeps its value). The deadline starts now. Throws std::runtime_error when the program
  // cannot be started.
  ChildProcess(const std::string& exe, const std::vector<std::string>& args, double timeout_seconds,
               const std::vector<std::string>& extra_env = {}, bool input = false);
  ~ChildProcess();  // a child still running is killed and reaped
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Reads exactly `n` bytes of the child's stdout; false at the end of its output or past the
  // deadline.
  bool read(void* data, size_t n);
  // Writes all of `data` to the child's stdin (a child started with `input`); false when the child
  // no longer reads it (it ended). Never raises SIGPIPE.
  bool write(const void* data, size_t n);
  // Ends the child's stdin: it reads end of file.
  void closeInput();
  // A new deadline, `timeout_seconds` from now (for a child that does one task after another).
  void restartDeadline(double timeout_seconds);
  // Waits for the child to end, killing it once the deadline has passed, and says how it ended.
  ChildExit wait();
  // The start of what the child wrote to stderr (since the last clearErrorOutput()).
  const std::string& errorOutput() const { return stderr_; }
  // Forgets it, including what the child wrote that was not read yet (for a child doing one task
  // after another: the next task's messages start clean).
  void clearErrorOutput();

 private:
  // Waits up to the deadline for either pipe; drains stderr. False past the deadline.
  bool waitForOutput();
  void drainStderr();
  int remainingMs() const;

  pid_t pid_ = -1;
  int out_ = -1, err_ = -1;  // read ends of the child's stdout and stderr
  int in_ = -1;              // our end of the child's stdin socket (with `input`)
  double deadline_ = 0;      // [s] on the steady clock
  bool timed_out_ = false;
  bool reaped_ = false;
  std::string stderr_;
};

}  // namespace graspsim
