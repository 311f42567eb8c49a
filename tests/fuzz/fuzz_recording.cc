// Trial recordings, recording.gsrec (core/sim/recording): the input is the file. Anything but a
// readable recording (a truncated tail is readable) must end in InputError.
#include <cstdint>
#include <string>

#include "core/common/error.h"
#include "core/sim/recording.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = graspsim::fuzz::writeInputFile(data, size, ".gsrec");
  try {
    graspsim::readRecording(path);
  } catch (const graspsim::InputError&) {
  }
  return 0;
}
