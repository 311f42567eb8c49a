// A helper process's end is told apart: its exit status, the signal that killed it, or the
// deadline that ran out; its output arrives byte-exact and its stderr is kept.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>

#include "core/io/child_process.h"

namespace graspsim {
namespace {

ChildExit runShell(const std::string& script, double timeout, std::string* out = nullptr, std::string* err = nullptr) {
  ChildProcess child("/bin/sh", {"-c", script}, timeout);
  if (out) {
    char buf[5] = {};
    if (child.read(buf, 5)) *out = std::string(buf, 5);
  }
  const ChildExit e = child.wait();
  if (err) *err = child.errorOutput();
  return e;
}

TEST(ChildProcess, ReportsExitStatusOutputAndStderr) {
  std::string out, err;
  const ChildExit e = runShell("printf hello; echo oops >&2; exit 7", 10, &out, &err);
  EXPECT_EQ(e.how, ChildExit::How::Exited);
  EXPECT_EQ(e.code, 7);
  EXPECT_EQ(out, "hello");
  EXPECT_EQ(err, "oops\n");
}

TEST(ChildProcess, ReportsTheSignalThatEndedIt) {
  const ChildExit e = runShell("kill -SEGV $$", 10);
  EXPECT_EQ(e.how, ChildExit::How::Signaled);
  EXPECT_EQ(e.code, SIGSEGV);
  EXPECT_EQ(signalName(SIGABRT), "SIGABRT");
}

TEST(ChildProcess, StopsAChildPastItsDeadline) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string out;
  const ChildExit e = runShell("exec sleep 30", 0.2, &out);
  EXPECT_EQ(e.how, ChildExit::How::TimedOut);
  EXPECT_TRUE(out.empty());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(ChildProcess, AMissingProgramIsAnError) {
  EXPECT_THROW(ChildProcess("/nonexistent/graspsim_helper", {}, 1), std::runtime_error);
}

}  // namespace
}  // namespace graspsim
