// The contact set file of `graspsim quality` (grasp/quality/contacts_file): the first byte picks
// JSON or YAML, the rest is the file. Bad input must end in InputError; a file that reads must
// write back.
#include <cstdint>
#include <string>

#include "core/common/error.h"
#include "grasp/quality/contacts_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* const kExtensions[] = {".json", ".yaml"};
  const auto in = graspsim::fuzz::splitChoice(data, size, 2);
  const std::string path = graspsim::fuzz::writeInputFile(in.data, in.size, kExtensions[in.choice]);
  try {
    graspsim::contactsToJson(graspsim::readContactsFile(path)).dump();
  } catch (const graspsim::InputError&) {
  }
  return 0;
}
