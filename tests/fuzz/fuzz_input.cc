#include "tests/fuzz/fuzz_input.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace graspsim::fuzz {

namespace {
const std::string& inputDir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::filesystem::path d = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
                              ("graspsim-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    static const std::string made = d.string();
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(made, ignored);
    });
    return made;
  }();
  return dir;
}
}  // namespace

std::string writeInputFile(const uint8_t* data, size_t size, const std::string& ext) {
  const std::string path = inputDir() + "/input" + ext;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("fuzz: cannot create " + path);
  const bool ok = std::fwrite(data, 1, size, f) == size;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("fuzz: cannot write " + path);
  return path;
}

Split splitChoice(const uint8_t* data, size_t size, size_t choices) {
  if (size == 0) return {0, data, 0};
  return {data[0] % choices, data + 1, size - 1};
}

}  // namespace graspsim::fuzz
