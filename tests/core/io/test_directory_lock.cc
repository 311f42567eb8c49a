// One run per output directory: a second lock on a held directory is refused with a message
// naming the holder; the lock is released when its holder ends, however it ends.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <optional>

#include <sys/wait.h>
#include <unistd.h>

#include "core/common/error.h"
#include "core/common/storage_error.h"
#include "core/io/directory_lock.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

fs::path lockDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_lock_" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

TEST(DirectoryLock, ASecondLockIsRefusedNamingTheHolder) {
  const fs::path dir = lockDir("held");
  DirectoryLock first(dir.string());
  try {
    DirectoryLock second(dir.string());
    FAIL() << "a held directory must be refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("in use by another graspsim run"), std::string::npos) << what;
    EXPECT_NE(what.find("pid " + std::to_string(::getpid()) + " on host "), std::string::npos) << what;
    EXPECT_NE(what.find("started 20"), std::string::npos) << what;
  }
}

TEST(DirectoryLock, IsFreeAgainOnceTheHolderIsGone) {
  const fs::path dir = lockDir("released");
  { DirectoryLock first(dir.string()); }
  EXPECT_NO_THROW(DirectoryLock again(dir.string()));
}

TEST(DirectoryLock, AKilledHolderLeavesNoStaleLock) {
  const fs::path dir = lockDir("killed");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {  // the test process has one thread, so its forked child may allocate
    try {
      DirectoryLock held(dir.string());
      char c = 1;
      if (::write(ready[1], &c, 1) != 1) ::_exit(1);
      for (;;) ::pause();
    } catch (...) {
      ::_exit(1);
    }
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_THROW(DirectoryLock busy(dir.string()), InputError);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_NO_THROW(DirectoryLock mine(dir.string()));
  ::close(ready[0]), ::close(ready[1]);
}

TEST(DirectoryLock, AMissingDirectoryIsAStorageError) {
  EXPECT_THROW(DirectoryLock lock("/nonexistent/graspsim/dir"), StorageError);
}

}  // namespace
}  // namespace graspsim
