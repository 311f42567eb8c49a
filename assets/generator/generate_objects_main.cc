// graspsim_make_objects OUTDIR: writes the bundled object database (OBJ meshes, scene-XML bodies,
// objects.json) into OUTDIR. The committed copy lives in assets/objects; tests/assets checks that
// a fresh run reproduces it byte for byte, so after changing a recipe, rerun this into that folder.
#include <cstdio>
#include <exception>
#include <string>

#include "assets/generator/object_files.h"

int main(int argc, char** argv) {
  const std::string usage = "usage: graspsim_make_objects OUTDIR\n";
  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    const bool asked = argc == 2;
    std::fputs(usage.c_str(), asked ? stdout : stderr);
    return asked ? 0 : 2;
  }
  try {
    for (const std::string& name : graspsim::objectgen::writeObjectDatabase(argv[1]))
      std::printf("wrote %s/%s\n", argv[1], name.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "graspsim_make_objects: %s\n", e.what());
    return 1;
  }
  return 0;
}
