#include "core/io/durable_files.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <fcntl.h>
#include <unistd.h>

#include "core/common/error.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
    out << text;
  }
  fs::rename(tmp, path);
}

namespace {

void cutTornLastLine(const std::string& path) {
  if (!fs::exists(path) || fs::file_size(path) == 0) return;
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  if (text.empty() || text.back() == '\n') return;
  const auto cut = text.find_last_of('\n');
  fs::resize_file(path, cut == std::string::npos ? 0 : cut + 1);
}

}  // namespace

void appendJsonLine(const std::string& path, const json& item) {
  cutTornLastLine(path);
  const std::string line = item.dump() + "\n";
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw std::runtime_error("cannot open '" + path + "'");
  const bool ok = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size()) && ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) throw std::runtime_error("cannot append to '" + path + "' (disk full?)");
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
