// The main of a fuzz target in an ordinary build: runs LLVMFuzzerTestOneInput once on every seed
// and past finding its manifest lists (tests/fuzz/CMakeLists.txt writes it), so they are checked
// by CTest without libFuzzer. A crash, a sanitizer report or an escaping exception fails the test.
//
// Manifest lines: "choices: .a .b" (the extensions the target's first byte picks between, maybe
// none), "seed: PATH" (a file, or every file under a directory; a file with one of the choices'
// extensions gets its index in front, as scripts/fuzz.sh gives it to libFuzzer), "raw: PATH"
// (inputs as libFuzzer saved them; a missing directory means no findings yet).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {
namespace fs = std::filesystem;

// The files under `root` (itself when it is a file), sorted, so runs are reproducible.
std::vector<fs::path> inputsUnder(const fs::path& root) {
  if (fs::is_regular_file(root)) return {root};
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<uint8_t> readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs every input under `root`, seeds with their choice byte; the number run.
size_t runAll(const fs::path& root, const std::vector<std::string>& choices, bool seed) {
  size_t runs = 0;
  for (const fs::path& file : inputsUnder(root)) {
    std::vector<uint8_t> bytes = readAll(file);
    const auto choice = std::find(choices.begin(), choices.end(), file.extension().string());
    if (seed && choice != choices.end()) bytes.insert(bytes.begin(), static_cast<uint8_t>(choice - choices.begin()));
    std::fprintf(stderr, "%s\n", file.c_str());
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    ++runs;
  }
  return runs;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || std::string(argv[1]) != "--manifest") {
    std::fprintf(stderr, "usage: %s --manifest FILE\n", argv[0]);
    return 1;
  }
  std::ifstream manifest(argv[2]);
  std::vector<std::string> choices;
  size_t runs = 0;
  for (std::string line; std::getline(manifest, line);) {
    const std::string kind = line.substr(0, line.find(':')), rest = line.substr(line.find(':') + 1);
    const fs::path path = rest.empty() ? fs::path() : fs::path(rest.substr(1));
    if (kind == "choices") {
      std::istringstream words(rest);
      for (std::string w; words >> w;) choices.push_back(w);
    } else if (kind == "raw" && !fs::exists(path)) {
      continue;
    } else if (!fs::exists(path)) {
      std::fprintf(stderr, "no such seed: %s\n", path.c_str());
      return 1;
    } else {
      runs += runAll(path, choices, kind == "seed");
    }
  }
  std::printf("%zu inputs ran\n", runs);
  return runs > 0 ? 0 : 1;
}
