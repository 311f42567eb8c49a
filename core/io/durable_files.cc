#include "core/io/durable_files.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/common/error.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

[[noreturn]] void storageFailure(const std::string& what, const std::string& path, int error) {
  throw StorageError("cannot " + what + " '" + path + "': " + std::strerror(error));
}

// An open file descriptor, closed on every path out.
class Fd {
 public:
  Fd(const std::string& path, int flags, mode_t mode = 0644) : fd_(::open(path.c_str(), flags | O_CLOEXEC, mode)) {}
  ~Fd() { close(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  bool ok() const { return fd_ >= 0; }
  // close(2)'s verdict: an NFS or quota write error may only show here.
  bool close() {
    const bool closed = fd_ < 0 || ::close(fd_) == 0;
    fd_ = -1;
    return closed;
  }

 private:
  int fd_;
};

// All of `data`, through short writes and signals; false with errno set on a failure.
bool writeAll(int fd, const char* data, size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd, data, n);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) return false;
    if (k == 0) return errno = ENOSPC, false;
    data += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

void cutTornLastLine(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec) || fs::file_size(path, ec) == 0) return;
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  if (text.empty() || text.back() == '\n') return;
  const auto cut = text.find_last_of('\n');
  fs::resize_file(path, cut == std::string::npos ? 0 : cut + 1, ec);
  if (ec) storageFailure("cut the torn last line of", path, ec.value());
}

std::string parentOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

}  // namespace

void syncDirectory(const std::string& dir) {
  Fd fd(dir, O_RDONLY | O_DIRECTORY);
  if (!fd.ok()) storageFailure("open directory", dir, errno);
  if (::fsync(fd.get()) != 0) storageFailure("sync directory", dir, errno);
}

void syncFilesIn(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    Fd fd(entry.path().string(), O_RDONLY);
    if (!fd.ok() || ::fsync(fd.get()) != 0) storageFailure("sync", entry.path().string(), errno);
  }
  if (ec) storageFailure("list directory", dir, ec.value());
  syncDirectory(dir);
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  Fd fd(tmp, O_WRONLY | O_CREAT | O_TRUNC);
  if (!fd.ok()) storageFailure("create", tmp, errno);
  auto fail = [&](const char* what, const std::string& name) {
    const int error = errno;
    fd.close();
    ::unlink(tmp.c_str());  // the old file stays whole; only the temporary goes
    storageFailure(what, name, error);
  };
  if (!writeAll(fd.get(), text.data(), text.size())) fail("write", tmp);
  if (::fsync(fd.get()) != 0) fail("sync", tmp);
  if (!fd.close()) fail("close", tmp);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename the new version over", path);
  syncDirectory(parentOf(path));
}

void appendJsonLine(const std::string& path, const json& item) {
  cutTornLastLine(path);
  const std::string line = item.dump() + "\n";
  struct stat before {};
  const bool existed = ::stat(path.c_str(), &before) == 0;
  Fd fd(path, O_WRONLY | O_CREAT | O_APPEND);
  if (!fd.ok()) storageFailure("open", path, errno);
  if (!writeAll(fd.get(), line.data(), line.size()) || ::fsync(fd.get()) != 0) {
    const int error = errno;
    // A part-written line is taken back, so the file ends on its last whole line.
    if (::ftruncate(fd.get(), existed ? before.st_size : 0) == 0) ::fsync(fd.get());
    storageFailure("append to", path, error);
  }
  if (!fd.close()) storageFailure("close", path, errno);
  if (!existed) syncDirectory(parentOf(path));
}

JsonLines readJsonLines(const std::string& path) {
  JsonLines out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  size_t start = 0;
  for (int number = 1; start < text.size(); ++number) {
    const size_t end = text.find('\n', start);
    const bool last_unterminated = end == std::string::npos;
    const std::string line = text.substr(start, last_unterminated ? std::string::npos : end - start);
    start = last_unterminated ? text.size() : end + 1;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(number);
    try {
      json item = json::parse(line);
      if (!item.is_object()) throw InputError(SourceLoc{path, number}, "expected a JSON object on each line");
      out.items.push_back(std::move(item));
      out.line_numbers.push_back(number);
    } catch (const json::exception& e) {
      if (!last_unterminated) throw InputError(SourceLoc{path, number}, std::string("malformed JSON line: ") + e.what());
      out.torn_last_line = where + ": torn last line skipped (a write cut short)";
    }
  }
  return out;
}

}  // namespace graspsim
