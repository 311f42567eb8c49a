// Helpers shared by the fuzz targets (docs/testing.md, "Fuzzing"): most readers take a path, so
// a fuzz input is written to a file of this process first, with the extension the reader
// dispatches on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace graspsim::fuzz {

// Writes `size` bytes to a file named input<ext> in a directory of this process (made on first
// use under $TMPDIR or /tmp, removed at exit) and returns its path; every input reuses it.
std::string writeInputFile(const uint8_t* data, size_t size, const std::string& ext);

// The first byte of an input picks one of `choices` (an extension, a mode); the rest is the
// payload. An empty input picks the first choice with an empty payload.
struct Split {
  size_t choice = 0;
  const uint8_t* data = nullptr;
  size_t size = 0;
};
Split splitChoice(const uint8_t* data, size_t size, size_t choices);

}  // namespace graspsim::fuzz
