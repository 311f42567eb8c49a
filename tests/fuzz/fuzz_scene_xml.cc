// Scene XML (core/io/scene_xml): the input is a scene file's text, loaded and compiled as a file
// in the bundled assets directory would be (so includes and meshes of the assets resolve). Bad
// input must end in InputError; anything else (a crash, a sanitizer report, another exception)
// is a finding.
#include <cstdint>
#include <string>

#include "core/common/error.h"
#include "core/io/scene_xml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  graspsim::SceneLoadOptions options;
  options.max_total_bytes = 4u << 20;  // the limit, not the input, bounds a load; smaller is faster
  try {
    graspsim::loadSceneString(xml, "fuzz.xml", GRASPSIM_ASSET_DIR, options);
  } catch (const graspsim::InputError&) {
  }
  return 0;
}
