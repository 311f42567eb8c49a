// Campaign files (grasp/campaign, read through core/io/config_file and core/io/strict_json): the
// first byte picks JSON or YAML, the rest is the file. Bad input must end in InputError.
#include <cstdint>
#include <string>

#include "core/common/error.h"
#include "grasp/campaign/campaign.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* const kExtensions[] = {".yaml", ".json"};
  const auto in = graspsim::fuzz::splitChoice(data, size, 2);
  const std::string path = graspsim::fuzz::writeInputFile(in.data, in.size, kExtensions[in.choice]);
  try {
    const graspsim::CampaignConfig c = graspsim::loadCampaign(path);
    graspsim::campaignToJson(c).dump();  // what the manifest stores must be writable
  } catch (const graspsim::InputError&) {
  }
  return 0;
}
